// creep_signature/creep_phases.cpp: see creep_phases.hpp.
#include "creep_signature/creep_phases.hpp"

#include "creep_signature/format.hpp"
#include "creep_signature/linear_view.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rptdem::tools {
namespace {

// The rows of the quasi-static part: strain and cracks (NaN kept) in [t_from, t_to].
struct part_rows {
  std::vector<double> t, y, cracks;
};

part_rows part_of(const stage_rows& s, double t_from, double t_to) {
  part_rows p;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] < t_from || s.time[i] > t_to || !std::isfinite(s.strain[i])) continue;
    p.t.push_back(s.time[i]);
    p.y.push_back(s.strain[i]);
    if (!s.cracks.empty()) p.cracks.push_back(s.cracks[i]);
  }
  return p;
}

log_primary_result log_primary(const log_bins& b, double T, double t_part,
                               const analysis_options& opt, std::vector<std::string>& notes) {
  log_primary_result p;
  const double split = opt.primary_mid * T;
  while (p.bins < b.size() && b.hi[p.bins] <= split * (1.0 + 1e-9)) ++p.bins;
  if (t_part < split * (1.0 - 1e-9)) {
    notes.push_back("the quasi-static part ends " + fmt(t_part) + " after the hold start, before " +
                    fmt(opt.primary_mid) + " x T_k: primary creep not judged");
    return p;
  }
  if (p.bins < 3) {
    notes.push_back("fewer than 3 log bins up to " + fmt(opt.primary_mid) +
                    " x T_k: primary creep not judged");
    return p;
  }
  p.evaluated = true;
  p.rate_early = rate_at(b, opt.primary_early * T);
  p.rate_mid = rate_at(b, split);
  if (p.rate_mid > 0.0) {
    p.ratio = p.rate_early / p.rate_mid;
  } else if (p.rate_early > 0.0) {
    p.ratio_infinite = true;
  }
  std::vector<double> lt, r, lt_pos, lr_pos;
  for (std::size_t j = 0; j < p.bins; ++j) {
    lt.push_back(std::log(b.t[j]));
    r.push_back(b.rate[j]);
    if (b.rate[j] > 0.0) {
      lt_pos.push_back(lt.back());
      lr_pos.push_back(std::log(b.rate[j]));
    }
  }
  p.rank_correlation = rank_correlation(lt, r);  // ranks of rate = ranks of ln rate
  if (lt_pos.size() < lt.size())
    notes.push_back(std::to_string(lt.size() - lt_pos.size()) +
                    " primary bins with a rate <= 0 left out of the power-law fit");
  const line_fit f = fit_line(lt_pos, lr_pos);
  if (lt_pos.size() >= 3) {
    p.exponent = -f.slope;
    p.exponent_r2 = f.r2;
    p.exponent_intercept = f.intercept;
  }
  p.pass = (p.ratio_infinite || p.ratio >= opt.primary_ratio_min) &&
           p.rank_correlation <= opt.primary_rank_max && p.exponent >= opt.primary_exponent_min;
  return p;
}

coupling_result coupling(const log_bins& b, const analysis_options& opt) {
  coupling_result c;
  if (b.crack_rate.size() != b.size() || b.size() < 3) return c;
  c.evaluated = true;
  c.bins = b.size();
  c.rank_correlation = rank_correlation(b.rate, b.crack_rate);
  c.correlated = c.rank_correlation >= opt.rank_correlation_min;
  c.hold_coupled = c.rank_correlation >= opt.hold_coupling_min;
  return c;
}

}  // namespace

void judge_creep_phases(const stage_rows& s, const analysis_options& opt, stage_result& r) {
  const double T = r.duration, t0 = r.t_hold, t_end = r.quasi_static.t_end;
  const part_rows p = part_of(s, t0, t_end);
  const double t_part = t_end - t0;
  const auto edges = log_edges(opt.bin_start * T, opt.primary_mid * T, t_part, opt.bins_per_decade);
  if (edges.empty())
    r.notes.push_back("the quasi-static part (" + fmt(t_part) + " from the hold start) ends " +
                      "before the first log bin at " + fmt(opt.bin_start) + " x T_k");
  r.bins = bin_rates(p.t, p.y, t0, edges, opt.min_bin_rows, p.cracks);
  if (!edges.empty() && r.bins.size() == 0)
    r.notes.push_back("no log bin holds " + std::to_string(opt.min_bin_rows) + " rows");
  if (r.bins.size() > 0) {
    const auto it = std::min_element(r.bins.rate.begin(), r.bins.rate.end());
    r.binned_rate_min = *it;
    r.t_binned_rate_min = t0 + r.bins.t[static_cast<std::size_t>(it - r.bins.rate.begin())];
    r.log_creep_coefficient = log_creep_coefficient(p.t, p.y, t0, r.bins);
  }
  r.primary = log_primary(r.bins, T, t_part, opt, r.notes);
  r.coupling = coupling(r.bins, opt);

  if (p.t.size() < opt.min_rows || !(t_part > 0.0)) {
    r.notes.push_back("fewer than " + std::to_string(opt.min_rows) +
                      " rows in the quasi-static part: secondary and tertiary not judged");
    return;
  }
  const rate_view v = make_view({p.t, p.y}, opt);
  r.secondary = secondary(v, opt, r.failure.failed ? t_part : T);
  if (r.bins.size() == 0)
    r.notes.push_back("no log bins: the tertiary rise is measured from the smoothed minimum");
  r.tertiary = tertiary(v, opt, r.binned_rate_min);
}

}  // namespace rptdem::tools
