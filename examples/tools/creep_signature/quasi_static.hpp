// creep_signature/quasi_static.hpp: the quasi-static part of a stage (theory §7.2.0). Under
// the time map a creep phase counts only while the run is quasi-static: the unbalanced-force
// ratio R_u at most its limit (1e-3) and kappa above its floor (the controller could still
// lower it). A failed stage that ends in rows that are not quasi-static ends in a collapse:
// that is the failure event, and its strain is not creep. It is "dynamic" when kappa sits at
// its floor with R_u above the limit: the clock is pinned and the strain is inertial.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace rptdem::tools {

struct quasi_static_limits {
  double unbalanced_max = 1e-3;  ///< [-] R_u at most this (theory §7.2.0)
  /// [-] the run's lowest allowed kappa; a row at it (within 1e-9 relative) is not
  /// quasi-static. NaN: kappa is not judged.
  double kappa_floor = std::numeric_limits<double>::quiet_NaN();
};

struct collapse_result {
  bool present = false;   ///< a failed stage that ends in rows that are not quasi-static
  bool dynamic = false;   ///< ... with a row at the kappa floor and R_u above the limit
  std::size_t rows = 0;   ///< its rows
  double duration = std::numeric_limits<double>::quiet_NaN();  ///< from the part's end to failure
  double strain = std::numeric_limits<double>::quiet_NaN();    ///< its strain, not creep
  /// From its first row at the kappa floor with R_u above the limit to failure (dynamic).
  double floor_duration = std::numeric_limits<double>::quiet_NaN();
  double floor_strain = std::numeric_limits<double>::quiet_NaN();
};

struct quasi_static_result {
  bool evaluated = false;  ///< an unbalanced or a kappa column was given
  /// The part's end (absolute time): the last quasi-static row before the rows that end the
  /// stage without being quasi-static, else the stage's last row.
  double t_end = std::numeric_limits<double>::quiet_NaN();
  double time = std::numeric_limits<double>::quiet_NaN();  ///< t_end - t_hold
  std::size_t rows = 0;         ///< rows in [t_hold, t_end]
  std::size_t other_rows = 0;   ///< of them, not quasi-static (bursts within the part)
  double other_time_fraction = 0.0;  ///< share of the part between rows not both quasi-static
  double other_strain = 0.0;         ///< strain over those intervals (kept in the creep strain)
  std::size_t tail_rows = 0;    ///< rows after t_end (a collapse in a failed stage)
  collapse_result collapse;
};

/// Whether a row is quasi-static: R_u (NaN when no column) and kappa (NaN when no column).
/// A row whose R_u is NaN while the column exists is not.
bool quasi_static_row(double unbalanced, bool has_unbalanced, double kappa, bool has_kappa,
                      const quasi_static_limits& lim);

/// The part of the rows in [t_hold, t_last] (`time` sorted; `unbalanced`, `kappa` the same
/// length or empty when not given). `failed`: the stage failed at t_last, so a non-quasi-static
/// end is its collapse.
quasi_static_result quasi_static_part(const std::vector<double>& time,
                                      const std::vector<double>& strain,
                                      const std::vector<double>& unbalanced,
                                      const std::vector<double>& kappa, double t_hold,
                                      double t_last, bool failed, const quasi_static_limits& lim);

}  // namespace rptdem::tools
