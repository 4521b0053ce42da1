// Determinism (design.md 5): 1 and 2 threads give bit-identical trajectories, and a run
// checkpointed, killed and restarted reproduces the uninterrupted run bit for bit.
#include <doctest/doctest.h>

#include "engine/checkpoint.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/presets.hpp"

#if defined(RPTDEM_ENGINE_HAVE_IO)
#include "io/checkpoint.hpp"
#endif

#include <omp.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

using namespace rptdem;
using hyb2 = engine::simulation<2, linear_model<2>, flat_joint_model<2, 2>>;

namespace {
void material(hyb2& s) {
  auto& lm = std::get<0>(s.params);
  lm.emod = 1e9;
  lm.kratio = 2.0;
  lm.mu = 0.6;
  lm.rpt = presets::slate();
  s.wall_params = lm;
  s.wall_params.mu = 0.0;
  auto& fj = std::get<1>(s.params);
  fj.emod = 1e9;
  fj.kratio = 2.0;
  fj.sigma_c = 1e6;
  fj.coh = 3e6;
  fj.phi_deg = 30.0;
  fj.mu = 0.6;
  fj.g_install = 2e-5;
  fj.rpt = presets::slate();
  s.settings.density = 2500.0;
  s.settings.kappa = 1e6;  // strong creep, so RPT paths run too
}

// A bonded sample after genesis and installation, built once (1 thread).
const hyb2& bonded_sample(engine::box<2>& b) {
  static std::optional<hyb2> s;
  static engine::box<2> bx;
  if (!s) {
    omp_set_num_threads(1);
    s.emplace();
    material(*s);
    engine::genesis_spec<2> g;
    g.size = vec<2>(3e-3, 3e-3);
    g.r_min = 1e-4;
    g.r_max = 1.5e-4;
    g.seed = 5;
    g.grow_steps = 2000;
    g.sigma0 = 2e5;
    g.settle_max = 40000;
    engine::radius_expansion(*s, g, bx);
    engine::install_spec in;
    in.gap = 2e-5;
    in.lm_fraction = 0.1;
    in.seed = 2;
    in.sigma_c_sd = 2e5;
    in.coh_sd = 6e5;
    engine::install_hybrid<1>(*s, in);
  }
  b = bx;
  return *s;
}

// Compression: y+ platen at constant velocity, x faces servo-held, y- fixed.
engine::protocol<hyb2> loading(const engine::box<2>& b, std::uint64_t steps) {
  engine::protocol<hyb2> pr;
  engine::stage<hyb2> st;
  st.name = "compress";
  st.steps = steps;
  st.axes.push_back({b.group[3], 1, engine::drive::velocity, -0.5});
  st.axes.push_back({b.group[2], 1, engine::drive::fixed});
  for (int f = 0; f < 2; ++f) {
    engine::axis_setting a;
    a.group = b.group[f];
    a.axis = 0;
    a.mode = engine::drive::servo;
    a.target = 2e5;
    st.axes.push_back(a);
  }
  st.on_step = [b](hyb2& s, double) { b.update_areas(s); };
  pr.stages.push_back(st);
  return pr;
}

// Everything a history would record, per step, as raw doubles.
void record(const hyb2& s, const engine::box<2>& b, std::vector<double>& h) {
  h.push_back(s.t_mech);
  h.push_back(b.stress(s, 3));
  h.push_back(b.stress(s, 0));
  h.push_back(s.kinetic_energy());
  h.push_back(s.energy.creep);
  h.push_back(static_cast<double>(s.cracks_tension + s.cracks_shear));
}
void final_state(const hyb2& s, std::vector<double>& h) {
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    h.push_back(s.P.x[i].x());
    h.push_back(s.P.x[i].y());
    h.push_back(s.P.w[i]);
  }
}
bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
}  // namespace

TEST_CASE("1 and 2 threads give bit-identical histories") {
  engine::box<2> b;
  const hyb2& base = bonded_sample(b);
  const auto saved = engine::omp_min_items;
  engine::omp_min_items = 1;  // exercise the threaded paths on this small sample
  std::vector<double> h1, h2;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    hyb2 s = base;
    auto pr = loading(b, 3000);
    auto& h = threads == 1 ? h1 : h2;
    while (!pr.done()) {
      pr.advance(s);
      record(s, b, h);
    }
    final_state(s, h);
    if (threads == 2) MESSAGE("cracks " << s.cracks_tension << " tension, " << s.cracks_shear << " shear");
  }
  engine::omp_min_items = saved;
  omp_set_num_threads(1);
  REQUIRE(h1.size() > 3000);
  CHECK(bit_identical(h1, h2));
}

#if defined(RPTDEM_ENGINE_HAVE_IO)
TEST_CASE("a killed-and-restarted run matches the uninterrupted one bit for bit") {
  engine::box<2> b;
  const hyb2& base = bonded_sample(b);
  const auto file = std::filesystem::temp_directory_path() / "rptdem_engine_restart_test.ckpt";
  const std::uint64_t total = 2000, at = 1100;
  std::vector<double> full, resumed;
  {
    hyb2 s = base;
    auto pr = loading(b, total);
    while (!pr.done()) {
      pr.advance(s);
      record(s, b, full);
    }
    final_state(s, full);
  }
  {
    hyb2 s = base;
    auto pr = loading(b, total);
    for (std::uint64_t k = 0; k < at; ++k) {
      pr.advance(s);
      record(s, b, resumed);
    }
    io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
    engine::save(s, w);
    engine::save(pr, w);
    w.commit(file);
  }  // the first process "dies" here
  {
    hyb2 s = base;  // a fresh process: same configuration, then the checkpoint
    auto pr = loading(b, total);
    io::checkpoint_reader r(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
    engine::load(s, r);
    engine::load(pr, r);
    r.expect_end();
    while (!pr.done()) {
      pr.advance(s);
      record(s, b, resumed);
    }
    final_state(s, resumed);
  }
  CHECK(bit_identical(full, resumed));
  // A checkpoint of another kind (3D, or another law set) is rejected with a clear error.
  CHECK_THROWS_AS(io::checkpoint_reader(file, "rptdem-engine3d-laws2", engine::checkpoint_version),
                  io::checkpoint_error);
  // A truncated file is rejected.
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  CHECK_THROWS_AS(io::checkpoint_reader(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version),
                  io::checkpoint_error);
  std::filesystem::remove(file);
}
#endif
