// creep_signature/synthetic.hpp: analytic creep curves (strain and its exact rate as
// functions of the time since stage start) for tests and the CLI fixture generator.
// - log_primary: eps = a ln(1 + t/tau), log-time primary creep (theory §7.3, Pusch 1984)
// - burgers:     eps = a (1 - exp(-t/tau)) + b t, Kelvin (primary) + dashpot (secondary)
// - three_stage: eps = a ln(1 + t/tau) + b t + c ((t_f - t)^-p - t_f^-p), diverging at t_f
// - linear:      eps = b t, steady creep only
// - power:       eps = a t^m, rate a m t^(m-1): power-law primary creep, decay exponent
//                p = 1 - m (Andrade's law: m = 1/3, p = 2/3)
#pragma once

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace rptdem::tools::synthetic {

struct curve {
  enum class kind { log_primary, burgers, three_stage, linear, power } k = kind::linear;
  double a = 0.0;    ///< [-] primary amplitude
  double tau = 1.0;  ///< [time] primary time scale
  double b = 0.0;    ///< [1/time] steady rate
  double c = 0.0;    ///< [time^p] tertiary amplitude
  double p = 1.0;    ///< [-] tertiary exponent
  double t_f = 1.0;  ///< [time] divergence time of three_stage
  double m = 1.0;    ///< [-] exponent of power (strain ~ t^m)

  double strain(double t) const {
    switch (k) {
      case kind::log_primary: return a * std::log1p(t / tau);
      case kind::burgers: return a * -std::expm1(-t / tau) + b * t;
      case kind::three_stage:
        return a * std::log1p(t / tau) + b * t + c * (std::pow(t_f - t, -p) - std::pow(t_f, -p));
      case kind::linear: return b * t;
      case kind::power: return a * std::pow(t, m);
    }
    return 0.0;
  }
  double rate(double t) const {
    switch (k) {
      case kind::log_primary: return a / (tau + t);
      case kind::burgers: return a / tau * std::exp(-t / tau) + b;
      case kind::three_stage: return a / (tau + t) + b + c * p * std::pow(t_f - t, -p - 1.0);
      case kind::linear: return b;
      case kind::power: return a * m * std::pow(t, m - 1.0);
    }
    return 0.0;
  }
};

inline curve log_primary(double a, double tau) { return {curve::kind::log_primary, a, tau}; }
inline curve burgers(double a, double tau, double b) { return {curve::kind::burgers, a, tau, b}; }
inline curve linear(double b) { return {curve::kind::linear, 0.0, 1.0, b}; }
/// eps = a t^m (Andrade: m = 1/3).
inline curve power(double a, double m) {
  curve c;
  c.k = curve::kind::power;
  c.a = a;
  c.m = m;
  return c;
}
inline curve three_stage(double a, double tau, double b, double c, double p, double t_f) {
  return {curve::kind::three_stage, a, tau, b, c, p, t_f};
}

/// n uniform sample times on [0, duration].
inline std::vector<double> uniform_times(double duration, std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i)
    t[i] = duration * static_cast<double>(i) / static_cast<double>(n - 1);
  return t;
}

/// 0, then n - 1 sample times evenly spaced in log time from `first` to `duration`: a DEM
/// history under a kappa that grows with the time since the hold began records about so.
inline std::vector<double> log_times(double first, double duration, std::size_t n) {
  std::vector<double> t(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    t[i] = first * std::pow(duration / first, static_cast<double>(i - 1) / static_cast<double>(n - 2));
  return t;
}

/// n sample times on [0, duration] with spacings drawn uniformly from [0.1, 1.9] x mean
/// (seeded), ends included: "uneven sampling" as DEM histories recorded on step counts give.
inline std::vector<double> uneven_times(double duration, std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.1, 1.9);
  std::vector<double> t(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + u(gen);
  for (auto& x : t) x *= duration / t.back();
  return t;
}

/// strain(t) + Gaussian noise of standard deviation sigma (seeded).
inline std::vector<double> sample(const curve& c, const std::vector<double>& t, double sigma = 0.0,
                                  unsigned seed = 1) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    y[i] = c.strain(t[i]) + (sigma > 0.0 ? sigma * noise(gen) : 0.0);
  return y;
}

}  // namespace rptdem::tools::synthetic
