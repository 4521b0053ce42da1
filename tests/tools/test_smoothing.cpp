// Time-based moving average and central-difference rate (theory §7 conventions).
#include "creep_signature/smoothing.hpp"
#include "creep_signature/synthetic.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using rptdem::tools::smoothed_history;
namespace syn = rptdem::tools::synthetic;

TEST_CASE("smoothing: a linear history is reproduced exactly, ends included, any sampling") {
  // The mean of a linear function over a symmetric window is its centre value, and the
  // window stays symmetric at the ends (it shrinks), so S(t) = y(t) and dS/dt = slope.
  const auto t = syn::uneven_times(50.0, 300, 3);
  std::vector<double> y;
  for (double x : t) y.push_back(3e-3 + 2e-5 * x);
  const smoothed_history s(t, y, 0.5);
  for (double x : {0.0, 0.1, 0.49, 7.3, 25.0, 49.7, 50.0}) {
    CHECK(s.value(x) == doctest::Approx(3e-3 + 2e-5 * x).epsilon(1e-12));
    CHECK(s.rate(x) == doctest::Approx(2e-5).epsilon(1e-9));
  }
}

TEST_CASE("smoothing: a quadratic gives mean t^2 + h^2/3 and the exact rate 2t inside") {
  // (1/2h) int_{t-h}^{t+h} u^2 du = t^2 + h^2/3; the central difference of S with step h
  // cancels the constant: ((t+h)^2 - (t-h)^2) / 2h = 2t. Sampling step 1e-3 adds only the
  // interpolation error d^2/6 ~ 2e-7 to S.
  const auto t = syn::uniform_times(10.0, 10001);
  std::vector<double> y;
  for (double x : t) y.push_back(x * x);
  const double h = 0.2;
  const smoothed_history s(t, y, h);
  for (double x : {1.0, 2.5, 5.0, 9.0}) {
    CHECK(s.value(x) == doctest::Approx(x * x + h * h / 3).epsilon(1e-6));
    CHECK(s.rate(x) == doctest::Approx(2 * x).epsilon(1e-6));
  }
}

TEST_CASE("smoothing: the average is over time, not over samples (uneven density)") {
  // A step y = 0 before t = 1, 1 after, sampled 100x denser before the step: the time-based
  // mean over [0.5, 1.5] is 1/2 whatever the density; a sample mean would give ~0.01.
  std::vector<double> t, y;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(0.999 * i / 1000.0);
    y.push_back(0.0);
  }
  for (int i = 0; i <= 10; ++i) {
    t.push_back(1.0 + i / 10.0);
    y.push_back(1.0);
  }
  const smoothed_history s(t, y, 0.5);
  // The interpolant ramps from 0 to 1 over [0.999, 1] (area 0.0005), then is 1 up to 1.5.
  CHECK(s.value(1.0) == doctest::Approx(0.5005).epsilon(1e-9));
}

TEST_CASE("smoothing: bad inputs are rejected") {
  CHECK_THROWS_AS(smoothed_history({0.0}, {1.0}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(smoothed_history({1.0, 1.0}, {1.0, 2.0}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(smoothed_history({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}, 1.0),
                  std::invalid_argument);
  CHECK_THROWS_AS(smoothed_history({0.0, 1.0}, {1.0, NAN}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(smoothed_history({0.0, 1.0}, {1.0, 2.0}, 0.0), std::invalid_argument);
}
