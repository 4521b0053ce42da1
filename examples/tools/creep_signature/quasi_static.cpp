// creep_signature/quasi_static.cpp: see quasi_static.hpp.
#include "creep_signature/quasi_static.hpp"

#include <cmath>
#include <limits>

namespace rptdem::tools {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool at_floor(double kappa, const quasi_static_limits& lim) {
  return std::isfinite(lim.kappa_floor) && kappa <= lim.kappa_floor * (1.0 + 1e-9);
}

}  // namespace

bool quasi_static_row(double unbalanced, bool has_unbalanced, double kappa, bool has_kappa,
                      const quasi_static_limits& lim) {
  if (has_unbalanced && !(unbalanced <= lim.unbalanced_max)) return false;
  if (has_kappa && std::isfinite(lim.kappa_floor) && !(kappa > lim.kappa_floor * (1.0 + 1e-9)))
    return false;
  return true;
}

quasi_static_result quasi_static_part(const std::vector<double>& time,
                                      const std::vector<double>& strain,
                                      const std::vector<double>& unbalanced,
                                      const std::vector<double>& kappa, double t_hold,
                                      double t_last, bool failed, const quasi_static_limits& lim) {
  quasi_static_result q;
  const bool has_u = !unbalanced.empty(), has_k = !kappa.empty() && std::isfinite(lim.kappa_floor);
  q.evaluated = has_u || has_k;
  std::vector<std::size_t> rows;  // the rows in [t_hold, t_last] with a finite strain
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= t_hold && time[i] <= t_last && std::isfinite(strain[i])) rows.push_back(i);
  if (rows.empty()) return q;
  std::vector<bool> qs(rows.size());
  for (std::size_t j = 0; j < rows.size(); ++j)
    qs[j] = quasi_static_row(has_u ? unbalanced[rows[j]] : nan, has_u,
                             has_k ? kappa[rows[j]] : nan, has_k, lim);
  // The part ends at the last quasi-static row (the first row when there is none).
  std::size_t last = rows.size() - 1;
  while (last > 0 && !qs[last]) --last;
  q.t_end = time[rows[last]];
  q.time = q.t_end - t_hold;
  q.rows = last + 1;
  q.tail_rows = rows.size() - 1 - last;
  double other_time = 0.0;
  for (std::size_t j = 0; j <= last; ++j) {
    if (!qs[j]) ++q.other_rows;
    if (j == 0 || (qs[j] && qs[j - 1])) continue;
    other_time += time[rows[j]] - time[rows[j - 1]];
    q.other_strain += strain[rows[j]] - strain[rows[j - 1]];
  }
  if (q.time > 0.0) q.other_time_fraction = other_time / q.time;
  if (failed && q.tail_rows > 0) {
    auto& c = q.collapse;
    c.present = true;
    c.rows = q.tail_rows;
    c.duration = time[rows.back()] - q.t_end;
    c.strain = strain[rows.back()] - strain[rows[last]];
    for (std::size_t j = last + 1; j < rows.size() && has_u && has_k && !c.dynamic; ++j)
      if (unbalanced[rows[j]] > lim.unbalanced_max && at_floor(kappa[rows[j]], lim)) {
        c.dynamic = true;
        c.floor_duration = time[rows.back()] - time[rows[j]];
        c.floor_strain = strain[rows.back()] - strain[rows[j]];
      }
  }
  return q;
}

}  // namespace rptdem::tools
