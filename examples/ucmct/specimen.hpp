// specimen.hpp: the UCMCT specimen on the example engine: the simulation type (2D, LM and
// flat joints), the faces of its box, the lateral servo and the history columns every phase
// records.
#pragma once

#include "engine/box.hpp"
#include "engine/output.hpp"
#include "engine/protocol.hpp"

#include "io/progress.hpp"

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"

#include <cstdint>
#include <string>

namespace ucmct {

inline constexpr int Dim = 2;
using sim_t = rptdem::engine::simulation<Dim, rptdem::linear_model<Dim>, rptdem::flat_joint_model<2, 2>>;
using box_t = rptdem::engine::box<Dim>;
// Face order of engine::box: x-, x+, y-, y+.
inline constexpr int face_bottom = 2, face_top = 3;

/// Lateral faces under a light servo: near-free faces whose walls still follow the sample,
/// so the lateral strain (and nu) is measured from their positions.
inline void lateral_servo(rptdem::engine::stage<sim_t>& st, const box_t& b, double conf) {
  for (int f = 0; f < 2; ++f) {
    rptdem::engine::axis_setting a;
    a.group = b.group[f];
    a.axis = 0;
    a.target = conf;
    a.v_max = 1.0;
    st.axes.push_back(a);
  }
}

/// The strain, stress and crack columns of every history (the box outlives the recorder).
inline void add_columns(rptdem::engine::recorder<sim_t>& rec, const box_t& b) {
  rec.add("axial_strain", [&b](const sim_t& x) { return b.strain(x, 1); });
  rec.add("axial_stress_Pa", [&b](const sim_t& x) { return b.stress(x, face_top); });
  rec.add("lateral_strain", [&b](const sim_t& x) { return b.strain(x, 0); });
  rec.add("lateral_stress_Pa", [&b](const sim_t& x) { return b.axis_stress(x, 0); });
  rec.add("cracks_total", [](const sim_t& x) {
    return static_cast<double>(x.broken_bonds());
  });
}

/// The progress line's numbers of a phase.
inline rptdem::io::progress_status progress_of(const sim_t& s, const box_t& b, std::string stage,
                                               double fraction) {
  return {.stage = std::move(stage), .fraction = fraction, .strain = b.strain(s, 1),
          .broken_bonds = static_cast<std::int64_t>(s.broken_bonds()),
          .step = static_cast<std::int64_t>(s.step_count())};
}

}  // namespace ucmct
