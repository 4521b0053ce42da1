// Adaptive kappa (engine/kappa_adapt.hpp, physics.md 5.6 item 5): the controller's rule, its
// input checks, the RPT clock it drives (t_RPT advances by exactly kappa dt per step, whatever
// kappa is) and a restart in the middle of an adaptation window.
#include <doctest/doctest.h>

#include "bonded_sample.hpp"
#include "engine/checkpoint.hpp"
#include "engine/kappa_adapt.hpp"

#if defined(RPTDEM_ENGINE_HAVE_IO)
#include "io/checkpoint.hpp"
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
double lab_duration(const held_sample& h) { return 3000.0 * 1e6 * h.s.dt; }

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

TEST_CASE("an adaptive hold follows its rule, and t_RPT advances by exactly kappa dt per step") {
  auto h = compressed();
  REQUIRE(h.target > 0.0);
  h.s.settings.lab_map = 1.0;
  const double lab_s = lab_duration(h);
  auto pr = hold(h, lab_s);
  const auto& a = pr.stages[0].adapt;
  double sum = 0.0, worst = 0.0, t0 = h.s.t_rpt, kappa_prev = a.kappa_max, last_kappa = 0.0,
         last_h = 0.0;
  std::uint64_t n = 0, k = 0, changes = 0, rule_breaks = 0;
  bool went_down = false, went_up = false;
  while (!pr.done()) {
    // The test's own window mean of the utilisation, sampled where the controller samples.
    if (k % a.sample_every == 0) {
      sum += h.s.unbalanced_ratio() / 1e-3;
      ++n;
    }
    const double before = h.s.t_rpt, before_mech = h.s.t_mech;
    pr.advance(h.s);
    ++k;
    const double kappa_step = kappa_prev;  // the kappa in force during this step
    last_kappa = kappa_step;
    last_h = h.s.t_mech - before_mech;
    worst = std::max(worst, std::fabs((h.s.t_rpt - before) / last_h - kappa_step) / kappa_step);
    if (k % a.every == 0) {
      const double mean = sum / static_cast<double>(n);
      const double expect = a.next(kappa_prev, mean);
      if (h.s.settings.kappa != expect) ++rule_breaks;
      if (expect < kappa_prev) went_down = true;
      if (expect > kappa_prev) went_up = true;
      if (expect != kappa_prev) ++changes;
      sum = 0.0;
      n = 0;
    }
    kappa_prev = h.s.settings.kappa;
    CHECK(kappa_prev >= a.kappa_min);
    CHECK(kappa_prev <= a.kappa_max);
  }
  MESSAGE("steps " << k << ", kappa changes " << changes << ", final kappa " << h.s.settings.kappa);
  CHECK(rule_breaks == 0);
  CHECK(went_down);  // kappa = 1e6 is far from quasi-static on this sample
  CHECK(changes == pr.adapt_changes);
  CHECK(worst < 1e-9);
  // The stage ends at the first step past its lab duration.
  CHECK(h.s.t_rpt - t0 >= lab_s);
  CHECK(h.s.t_rpt - t0 - last_kappa * last_h < lab_s);
  MESSAGE("kappa raised again after a fall: " << std::string(went_up ? "yes" : "no"));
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
      h.push_back(x.s.t_rpt);
      h.push_back(x.s.settings.kappa);
      h.push_back(x.b.stress(x.s, 3));
      h.push_back(x.s.energy.creep);
      h.push_back(pr.kappa_now);  // and the controller's window, so a lost sum shows at once
      h.push_back(pr.adapt_sum);
      h.push_back(static_cast<double>(pr.adapt_n));
    }
    return h;
  };
  const auto full = run(false), resumed = run(true);
  REQUIRE(full.size() > 4 * at);
  CHECK(full.size() == resumed.size());
  CHECK(std::memcmp(full.data(), resumed.data(), full.size() * sizeof(double)) == 0);
  std::filesystem::remove(file);
}
#endif
