// tests/engine/bonded_sample.hpp: a small bonded hybrid sample (genesis + installation, built
// once per process) and a compression protocol, shared by the determinism and adaptive-kappa
// tests.
#pragma once

#include "drivers/rock_material.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "engine/protocol.hpp"
#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <omp.h>

#include <optional>

namespace rptdem::test {
using hyb2 = engine::simulation<2, linear_model<2>, flat_joint_model<2, 2>>;

inline void material(hyb2& s) {
  engine::set_rock(s, {.lm = {.emod = 1e9, .kratio = 2.0, .mu = 0.6},
                       .fj = {.emod = 1e9, .kratio = 2.0, .sigma_c = 1e6, .coh = 3e6,
                              .phi_deg = 30.0, .mu = 0.6, .g_install = 2e-5},
                       .wall_mu = 0.0, .rpt = presets::slate()});
  s.settings.density = 2500.0;
  s.set_kappa(1e6);  // strong creep, so RPT paths run too
}

// A bonded sample after genesis and installation, built once (1 thread).
inline const hyb2& bonded_sample(engine::box<2>& b) {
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
inline engine::protocol<hyb2> loading(const engine::box<2>& b, std::uint64_t steps) {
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

}  // namespace rptdem::test
