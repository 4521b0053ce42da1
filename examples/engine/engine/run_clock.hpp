// engine/run_clock.hpp: the clocks of a run (theory §1.6.5, §1.6.8): steps, mechanical time,
// RPT time and the time step, and kappa = dt_RPT / dt, which every kinematics the engine
// builds carries. The simulation owns one run_clock; nothing else keeps a copy of kappa.
#pragma once

#include "rptdem/core/parameter_error.hpp"

#include <cstdint>

namespace rptdem::engine {

class run_clock {
 public:
  std::uint64_t step_count() const { return steps_; }
  double t_mech() const { return t_mech_; }  ///< mechanical time [s]
  double t_rpt() const { return t_rpt_; }    ///< RPT time, the paper's t_DEM [s]
  double dt() const { return dt_; }          ///< current time step [s]
  /// The RPT time scale kappa = dt_RPT / dt in force [-] (theory §1.6.5).
  double kappa() const { return kappa_; }

  /// Throws parameter_error unless kappa >= 0 (0: steps without RPT).
  void set_kappa(double k) {
    check::non_negative("kappa", k, "-");
    kappa_ = k;
  }
  void set_dt(double h) { dt_ = h; }
  /// The times of a step of length h: t_mech += h, t_RPT += kappa h.
  void advance(double h) {
    t_mech_ += h;
    t_rpt_ += kappa_ * h;
  }
  void count_step() { ++steps_; }
  /// Both times back to 0 (the host's tests start after sample preparation).
  void reset_times() {
    t_mech_ = 0.0;
    t_rpt_ = 0.0;
  }

  /// The checkpoint fields (engine/checkpoint.hpp), C = run_clock or const run_clock.
  template <class C, class A>
  static void fields(C& c, A& a) {
    a(c.steps_); a(c.t_mech_); a(c.t_rpt_); a(c.dt_); a.kappa(c);
  }

 private:
  std::uint64_t steps_ = 0;
  double t_mech_ = 0.0;
  double t_rpt_ = 0.0;
  double dt_ = 0.0;
  double kappa_ = 1.0;
};

}  // namespace rptdem::engine
