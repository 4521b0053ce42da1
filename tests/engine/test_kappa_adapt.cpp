// Adaptive kappa (engine/kappa_adapt.hpp, theory §5.6 item 5): the controller's rule, its
// input checks, the RPT clock it drives (t_RPT advances by exactly kappa dt per step, whatever
// kappa is) and a restart in the middle of an adaptation window.
#include <doctest/doctest.h>

#include "bonded_sample.hpp"
#include "engine/checkpoint.hpp"
#include "engine/kappa_adapt.hpp"

#if defined(RPTDEM_ENGINE_HAVE_IO)
#include "io/checkpoint.hpp"
#include "legacy_saver.hpp"
#endif

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace rptdem;
using test::bonded_sample;
using test::hyb2;

TEST_CASE("kappa_adapt: halve above 1, double below `low`, keep between, clamp to the bounds") {
  engine::kappa_adapt<hyb2> a;
  a.kappa_max = 1e4;
  a.kappa_min = 100.0;
  a.low = 0.25;
  CHECK(a.next(1e4, 1.5) == 5e3);
  CHECK(a.next(1e4, 0.1) == 1e4);    // at the upper bound
  CHECK(a.next(1e3, 0.1) == 2e3);
  CHECK(a.next(1e3, 0.5) == 1e3);    // inside the band: unchanged
  CHECK(a.next(1e3, 1.0) == 1e3);    // exactly at the limit is still quasi-static
  CHECK(a.next(150.0, 9.0) == 100.0);  // clamped at kappa_min
  CHECK(a.clamp(1e6) == 1e4);
  CHECK(a.clamp(1.0) == 100.0);
  CHECK_NOTHROW(a.validate());
}

TEST_CASE("kappa_adapt: the lag cap keeps kappa relax_time within lag_fraction of the hold time") {
  engine::kappa_adapt<hyb2> a;
  a.kappa_max = 1e8;
  a.kappa_min = 100.0;
  // Off by default: the rule alone, whatever the time.
  CHECK_FALSE(a.lag_capped());
  CHECK(std::isinf(a.lag_cap(1.0)));
  CHECK(a.next(1e3, 0.1, 1e-9) == a.next(1e3, 0.1));
  a.lag_fraction = 0.5;
  a.relax_time = 1e-4;  // [s]
  CHECK_NOTHROW(a.validate());
  // 2 s of RPT time into the hold: kappa 1e4 makes the 1e-4 s relaxation last 1 s of RPT time.
  CHECK(a.lag_cap(2.0) == doctest::Approx(1e4).epsilon(1e-15));
  CHECK(a.next(8e3, 0.1, 2.0) == doctest::Approx(1e4).epsilon(1e-15));  // the rule's 1.6e4, capped
  CHECK(a.next(4e3, 0.1, 2.0) == 8e3);     // the rule's doubling fits under the cap
  CHECK(a.next(4e3, 0.5, 2.0) == 4e3);     // kept
  CHECK(a.next(3e4, 1.5, 2.0) == doctest::Approx(1e4).epsilon(1e-15));  // halved, still capped
  CHECK(a.next(1e3, 1.5, 2.0) == 500.0);   // halved below the cap: the rule decides
  CHECK(a.next(1e3, 0.1, 0.0) == 100.0);   // at the hold start the cap is 0: kappa_min
  // The cap grows linearly with the hold: kappa follows it by small steps, not by factors of 2.
  CHECK(a.next(1e4, 0.1, 2.02) == doctest::Approx(1.01e4).epsilon(1e-15));
}

namespace {
// The controller's decisions on an analytic creep curve e(t_c) (t_c from the settled start),
// the RPT clock advancing by every kappa dt per window; utilisation u every window.
struct curve_run {
  std::vector<double> t, tau, kappa;  // per decision: RPT time since the start, tau, kappa
  engine::kappa_memory m;
};

template <class E>
curve_run run_curve(const engine::kappa_adapt<hyb2>& a, E e_of, double dt, double t_end,
                    double u = 0.1) {
  curve_run r;
  r.m = a.begin(a.kappa_min);
  double t = 0.0;
  while (t < t_end) {
    t += static_cast<double>(a.every) * r.m.kappa * dt;
    if (t >= t_end) break;
    r.m.sum = u;
    r.m.n = 1;
    a.decide(r.m, t, e_of(t));
    r.t.push_back(t);
    r.tau.push_back(r.m.time_scale);
    r.kappa.push_back(r.m.kappa);
  }
  return r;
}

engine::kappa_adapt<hyb2> rate_capped() {
  engine::kappa_adapt<hyb2> a;
  a.kappa_max = 1e12;
  a.kappa_min = 1.0;
  a.every = 200;
  a.lag_fraction = 0.1;
  a.relax_time = 2000.0 * 1e-8;  // 2,000 steps of dt = 1e-8 s
  return a;
}
}  // namespace

TEST_CASE("kappa_adapt: in decelerating creep the time scale is the time since settling") {
  // A concave creep curve (rate falling) has eps / eps_dot >= t and no rising rate, so
  // tau = t exactly and kappa follows the cap lag_fraction t / relax_time.
  const auto a = rate_capped();
  const double dt = 1e-8;
  for (int shape = 0; shape < 2; ++shape) {
    auto e = [shape](double t) {
      return shape == 0 ? 1e-4 * std::cbrt(t) : 1e-5 * std::log1p(t / 1e-3);  // Andrade, log
    };
    const auto r = run_curve(a, e, dt, 100.0);
    REQUIRE(r.t.size() > 100);
    CHECK(r.m.settled);
    CHECK(r.m.t_settled == r.t.front());  // the first window was quasi-static
    double worst = 0.0, worst_kappa = 0.0;
    for (std::size_t k = 1; k < r.t.size(); ++k) {
      const double t_c = r.t[k] - r.m.t_settled;
      worst = std::max(worst, std::fabs(r.tau[k] / t_c - 1.0));
      // u = 0.1 asks the rule to double, so kappa is the cap itself (or the floor below it).
      const double expect = std::max(a.kappa_min, a.lag_cap(t_c));
      worst_kappa = std::max(worst_kappa, std::fabs(r.kappa[k] / expect - 1.0));
    }
    MESSAGE("shape " << shape << ": " << r.t.size() << " decisions, final kappa " << r.kappa.back());
    CHECK(worst < 1e-12);
    CHECK(worst_kappa < 1e-12);
    CHECK_FALSE(r.m.collapsed());
  }
}

TEST_CASE("kappa_adapt: tertiary creep lowers the time scale to the remaining time") {
  // eps = -A ln(1 - t/t_f): eps_dot = A / (t_f - t), whose rise time eps_dot / eps_ddot is
  // the remaining time t_f - t. The controller must follow it down, with kappa falling.
  const auto a = rate_capped();
  const double dt = 1e-8, t_f = 10.0;
  auto e = [t_f](double t) { return -1e-4 * std::log1p(-t / t_f); };
  const auto r = run_curve(a, e, dt, t_f * (1.0 - 1e-4));
  double worst_hi = 0.0, worst_lo = 1e300, kappa_at_1pc = 0.0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    const double left = t_f - r.t[k];
    if (left > 0.1 * t_f || left < 1e-3 * t_f) continue;
    worst_hi = std::max(worst_hi, r.tau[k] / left);
    worst_lo = std::min(worst_lo, r.tau[k] / left);
    if (left < 0.01 * t_f && kappa_at_1pc == 0.0) kappa_at_1pc = r.kappa[k];
  }
  MESSAGE("tau / (t_f - t) over the last decade before t_f: " << worst_lo << " .. " << worst_hi);
  CHECK(worst_hi < 2.0);  // the rate's lag is of the order of lag_fraction tau
  CHECK(worst_lo > 0.5);
  // A cap on the time since settling alone would allow lag_fraction t_f / relax_time here.
  CHECK(kappa_at_1pc < 0.02 * a.lag_cap(t_f));
  CHECK(kappa_at_1pc > 0.0);
}

TEST_CASE("kappa_adapt: a collapse is the utilisation over its limit at the floor, held") {
  auto a = rate_capped();
  a.collapse_windows = 5;
  engine::kappa_memory m = a.begin(1.0);
  double t = 0.0;
  auto window = [&](double u) {
    t += static_cast<double>(a.every) * m.kappa * 1e-8;
    m.sum = u;
    m.n = 1;
    return a.decide(m, t, std::nan(""));
  };
  // Before it settles, a stage over its limits at the floor has not collapsed.
  for (int k = 0; k < 20; ++k) window(3.0);
  CHECK_FALSE(m.settled);
  CHECK_FALSE(m.collapsed());
  for (int k = 0; k < 5000 && m.kappa < 1e3; ++k) window(0.1);  // settled; kappa climbs
  REQUIRE(m.settled);
  REQUIRE(m.kappa > 100.0);
  // A burst that the rule answers before kappa reaches the floor: no collapse.
  for (int k = 0; k < 3; ++k) window(3.0);
  for (int k = 0; k < 5; ++k) window(0.5);
  CHECK_FALSE(m.collapsed());
  // Over the limit for good: kappa halves down to the floor, then 5 windows there.
  std::uint64_t to_floor = 0;
  while (m.kappa > a.kappa_min) {
    window(3.0);
    ++to_floor;
  }
  const double onset = m.last_t;  // the first window at the floor starts here
  for (int k = 0; k < 4; ++k) window(3.0);
  CHECK_FALSE(m.collapsed());
  window(3.0);
  CHECK(m.collapsed());
  CHECK(m.collapse_t == onset);
  window(3.0);
  CHECK(m.collapse_t == onset);  // the same collapse goes on
  // A stage that recovers was not failing: the collapse ends with the run of windows.
  window(0.5);
  CHECK_FALSE(m.collapsed());
  MESSAGE("halvings to the floor: " << to_floor);
}

TEST_CASE("kappa_adapt: bad settings name the setting") {
  auto fails_on = [](auto change, const char* name) {
    engine::kappa_adapt<hyb2> a;
    a.kappa_max = 1e4;
    change(a);
    try {
      a.validate();
    } catch (const parameter_error& e) {
      return e.name() == name;
    }
    return false;
  };
  CHECK(fails_on([](auto& a) { a.kappa_min = 0.0; }, "kappa_adapt.kappa_min"));
  CHECK(fails_on([](auto& a) { a.kappa_min = 2e4; }, "kappa_adapt.kappa_max"));
  CHECK(fails_on([](auto& a) { a.factor = 1.0; }, "kappa_adapt.factor"));
  CHECK(fails_on([](auto& a) { a.low = 1.5; }, "kappa_adapt.low"));
  CHECK(fails_on([](auto& a) { a.every = 0; }, "kappa_adapt.every"));
  CHECK(fails_on([](auto& a) { a.sample_every = 1000; }, "kappa_adapt.sample_every"));
  CHECK(fails_on([](auto& a) { a.lag_fraction = -0.1; }, "kappa_adapt.lag_fraction"));
  CHECK(fails_on([](auto& a) { a.lag_fraction = 0.5; }, "kappa_adapt.relax_time"));
  CHECK(fails_on(
      [](auto& a) {
        a.lag_fraction = 0.5;
        a.relax_time = -1.0;
      },
      "kappa_adapt.relax_time"));
}

namespace {
// The bonded sample compressed, then a creep hold at the reached stress with adaptive kappa.
struct held_sample {
  hyb2 s;
  engine::box<2> b;
  double target = 0.0;
};

held_sample compressed() {
  held_sample h;
  h.s = bonded_sample(h.b);
  auto pr = test::loading(h.b, 1500);
  pr.run_stage(h.s);
  h.target = h.b.stress(h.s, 3);
  return h;
}

// At least 3,000 steps at kappa_max (lab_map = 1: lab time = RPT time).
double lab_duration(const held_sample& h) { return 3000.0 * 1e6 * h.s.dt(); }

engine::protocol<hyb2> hold(const held_sample& h, double lab_s) {
  engine::protocol<hyb2> pr;
  engine::stage<hyb2> st;
  st.name = "hold";
  st.duration_lab = lab_s;
  engine::axis_setting top{h.b.group[3], 1};
  top.target = h.target;
  st.axes.push_back(top);
  st.axes.push_back({h.b.group[2], 1, engine::drive::fixed});
  st.on_step = [b = h.b](hyb2& s, double) { b.update_areas(s); };
  st.adapt.kappa_max = 1e6;  // the material's kappa: strong creep, far from quasi-static
  st.adapt.kappa_min = 1e5;
  st.adapt.every = 200;
  st.adapt.sample_every = 10;
  pr.stages.push_back(st);
  return pr;
}
}  // namespace

TEST_CASE("the simulation owns kappa: set_kappa rejects a negative or NaN value by name") {
  hyb2 s;
  CHECK(s.kappa() == 1.0);
  s.set_kappa(0.0);  // a step without RPT is allowed
  CHECK(s.kappa() == 0.0);
  s.set_kappa(250.0);
  CHECK(s.kappa() == 250.0);
  for (double bad : {-1.0, std::nan("")}) {
    try {
      s.set_kappa(bad);
      FAIL("set_kappa accepted " << bad);
    } catch (const parameter_error& e) {
      const std::string what = e.what();
      CHECK(what.find("kappa") != std::string::npos);
      CHECK(what.find(bad < 0.0 ? "-1" : "nan") != std::string::npos);
    }
  }
  CHECK(s.kappa() == 250.0);  // unchanged by the rejected values
}

TEST_CASE("an adaptive hold follows its rule, and t_RPT advances by exactly kappa dt per step") {
  auto h = compressed();
  REQUIRE(h.target > 0.0);
  h.s.settings.lab_map = 1.0;
  const double lab_s = lab_duration(h);
  auto pr = hold(h, lab_s);
  const auto& a = pr.stages[0].adapt;
  double sum = 0.0, worst = 0.0, t0 = h.s.t_rpt(), kappa_prev = a.kappa_max, last_kappa = 0.0,
         last_h = 0.0;
  std::uint64_t n = 0, k = 0, changes = 0, rule_breaks = 0;
  bool went_down = false, went_up = false;
  while (!pr.done()) {
    // The test's own window mean of the utilisation, sampled where the controller samples.
    if (k % a.sample_every == 0) {
      sum += h.s.unbalanced_ratio() / 1e-3;
      ++n;
    }
    const double before = h.s.t_rpt(), before_mech = h.s.t_mech();
    pr.advance(h.s);
    ++k;
    const double kappa_step = kappa_prev;  // the kappa in force during this step
    last_kappa = kappa_step;
    last_h = h.s.t_mech() - before_mech;
    worst = std::max(worst, std::fabs((h.s.t_rpt() - before) / last_h - kappa_step) / kappa_step);
    if (k % a.every == 0) {
      const double mean = sum / static_cast<double>(n);
      const double expect = a.next(kappa_prev, mean);
      if (h.s.kappa() != expect) ++rule_breaks;
      if (expect < kappa_prev) went_down = true;
      if (expect > kappa_prev) went_up = true;
      if (expect != kappa_prev) ++changes;
      sum = 0.0;
      n = 0;
    }
    kappa_prev = h.s.kappa();
    CHECK(kappa_prev >= a.kappa_min);
    CHECK(kappa_prev <= a.kappa_max);
  }
  MESSAGE("steps " << k << ", kappa changes " << changes << ", final kappa " << h.s.kappa());
  CHECK(rule_breaks == 0);
  CHECK(went_down);  // kappa = 1e6 is far from quasi-static on this sample
  CHECK(changes == pr.control.changes);
  CHECK(worst < 1e-9);
  // The stage ends at the first step past its lab duration.
  CHECK(h.s.t_rpt() - t0 >= lab_s);
  CHECK(h.s.t_rpt() - t0 - last_kappa * last_h < lab_s);
  MESSAGE("kappa raised again after a fall: " << std::string(went_up ? "yes" : "no"));
}

TEST_CASE("a lag-capped hold never lets the relaxation outlast lag_fraction of its creep time") {
  auto h = compressed();
  REQUIRE(h.target > 0.0);
  h.s.settings.lab_map = 1.0;
  auto pr = hold(h, 4e7 * h.s.dt());
  auto& a = pr.stages[0].adapt;
  a.kappa_min = 1e3;
  a.lag_fraction = 0.5;
  a.relax_time = 2000.0 * h.s.dt();  // the cap passes kappa_min after 4e6 dt of RPT time
  const double t0 = h.s.t_rpt();
  double sum = 0.0, worst = 0.0, growth_error = 0.0, window_dt = 0.0;
  std::uint64_t n = 0, k = 0, rule_breaks = 0, capped = 0, capped_pairs = 0;
  bool prev_capped = false;
  while (!pr.done()) {
    if (k % a.sample_every == 0) {
      sum += h.s.unbalanced_ratio() / 1e-3;
      ++n;
    }
    const double before = h.s.kappa();
    window_dt += h.s.dt();  // the engine's step may change within a window
    pr.advance(h.s);
    ++k;
    // The cap's time: since the stage settled (its first quasi-static window), else since
    // the start.
    const double since = h.s.t_rpt() - t0 - (pr.control.settled ? pr.control.t_settled : 0.0),
                 kappa = h.s.kappa();
    if (k % a.every == 0) {
      const double mean = sum / static_cast<double>(n);
      if (kappa != a.next(before, mean, since)) ++rule_breaks;
      const bool is_capped = a.next(before, mean) > kappa && kappa > a.kappa_min;
      if (is_capped) ++capped;
      // Two capped decisions in a row: kappa is the cap, which is proportional to the hold
      // time, and that grew by the window's steps of kappa dt, so the ratio is exactly
      // 1 + lag_fraction sum(dt) / relax_time (1.05 here), not the rule's factor of 2.
      if (is_capped && prev_capped) {
        ++capped_pairs;
        const double expect = 1.0 + a.lag_fraction * window_dt / a.relax_time;
        growth_error = std::max(growth_error, std::fabs(kappa / before / expect - 1.0));
      }
      prev_capped = is_capped;
      sum = 0.0;
      n = 0;
      window_dt = 0.0;
    }
    // The invariant, from the physics of the cap: kappa relax_time <= lag_fraction t_since.
    if (kappa > a.kappa_min)
      worst = std::max(worst, kappa * a.relax_time / (a.lag_fraction * since));
  }
  MESSAGE("steps " << k << ", capped decisions " << capped << " (" << capped_pairs
                   << " in a row), final kappa " << h.s.kappa());
  CHECK(rule_breaks == 0);
  CHECK(capped > 5);  // the cap binds on this sample
  CHECK(capped_pairs > 0);
  CHECK(worst <= 1.0 + 1e-12);
  CHECK(growth_error < 1e-9);
}

#if defined(RPTDEM_ENGINE_HAVE_IO)
TEST_CASE("a run restarted in the middle of an adaptation window matches the uninterrupted one") {
  const auto base = compressed();
  const auto file = std::filesystem::temp_directory_path() / "rptdem_kappa_adapt_restart.ckpt";
  const std::uint64_t at = 1337;  // not a multiple of `every` or `sample_every`
  auto run = [&](bool interrupt) {
    std::vector<double> h;
    held_sample x = base;
    auto pr = hold(x, lab_duration(base));
    std::uint64_t k = 0;
    while (!pr.done()) {
      pr.advance(x.s);
      if (++k == at && interrupt) {
        io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
        engine::save(x.s, w);
        engine::save(pr, w);
        w.commit(file);
        x = base;  // the process "dies": a fresh sample from the same configuration
        pr = hold(x, lab_duration(base));
        io::checkpoint_reader r(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
        engine::load(x.s, r);
        engine::load(pr, r);
        r.expect_end();
      }
      h.push_back(x.s.t_rpt());
      h.push_back(x.s.kappa());
      h.push_back(x.b.stress(x.s, 3));
      h.push_back(x.s.energy().creep);
      h.push_back(pr.control.kappa);  // and the controller's window, so a lost sum shows at once
      h.push_back(pr.control.sum);
      h.push_back(static_cast<double>(pr.control.n));
    }
    return h;
  };
  const auto full = run(false), resumed = run(true);
  REQUIRE(full.size() > 4 * at);
  CHECK(full.size() == resumed.size());
  CHECK(std::memcmp(full.data(), resumed.data(), full.size() * sizeof(double)) == 0);
  std::filesystem::remove(file);
}

namespace {
// Writes the layout of version 2, where kappa followed the simulation's record.
template <class W>
struct v2_saver : test::raw_saver<W> {
  template <class S>
  void kappa(const S&) {}
};
}  // namespace

TEST_CASE("checkpoint: version 2 (kappa after the record) loads; version 1 is refused") {
  const auto file = std::filesystem::temp_directory_path() / "rptdem_kappa_v2.ckpt";
  hyb2 s = compressed().s;
  s.set_kappa(3.5e4);
  {
    io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), 2);
    v2_saver<io::checkpoint_writer> a{{{w}}};
    engine::detail::state_fields(s, a);
    w.put(s.kappa());
    w.commit(file);
  }
  hyb2 t = compressed().s;
  {
    io::checkpoint_reader r(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
    engine::load(t, r);
    r.expect_end();
  }
  CHECK(t.kappa() == 3.5e4);
  CHECK(t.t_rpt() == s.t_rpt());
  CHECK(t.step_count() == s.step_count());
  {
    io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), 1);
    v2_saver<io::checkpoint_writer> a{{{w}}};
    engine::detail::state_fields(s, a);
    w.commit(file);
  }
  io::checkpoint_reader r(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
  try {
    engine::load(t, r);
    FAIL("a version-1 checkpoint was loaded");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.find("version 1") != std::string::npos);
    CHECK(what.find("kappa") != std::string::npos);
  }
  std::filesystem::remove(file);
}
#endif
