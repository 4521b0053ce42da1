// short_term.hpp: the short-term test (theory §6(a)) on a copy of the installed sample: the
// platen fast while the sample is elastic and slow near the peak; it measures sigma_peak, the
// strain at the peak, E and nu, which set the creep stages.
#pragma once

#include "specimen.hpp"
#include "ucmct_config.hpp"

#include "engine/measure.hpp"

#include "io/config.hpp"
#include "io/files.hpp"
#include "io/output.hpp"
#include "io/plots.hpp"
#include "io/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace ucmct {

struct short_term_result {
  double sigma_peak = 0.0, eps_peak = 0.0, E = 0.0, nu = 0.0, ru_at_peak = 0.0;
  double v_at_peak = 0.0;  ///< platen speed in force at the peak [m/s]
  double v_fit = 0.0;      ///< platen speed of the rows E and nu are fitted on [m/s]
  double t_lab_s = 0.0;    ///< lab duration of the test [s]
  double nu_walls = 0.0;  ///< nu from the side-wall positions instead of the grains
  std::uint64_t steps = 0;
  double wall_s = 0.0;
  bool ran = false;
};

/// Least-squares slope of y on x.
inline double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 2) return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// The recorded rows of the test that the moduli are fitted on.
struct short_term_rows {
  std::vector<double> eps, sig, lat, reps, rlat, vel;
};

/// E, nu (from the grains of the central region) and nu from the side walls, fitted on the
/// pre-peak rows between short.fit_lo and short.fit_hi of sigma_peak, of one platen speed
/// only: the switch to the slow speed sheds the fast part's inertial overstress, a kink that
/// a fit across it reads as a 3 % softer modulus. The fast rows if at least 5 lie in the
/// range, else the slow ones.
inline void fit_moduli(short_term_result& r, const short_term_rows& w, double fit_lo,
                       double fit_hi, double v_fast, double v_slow) {
  std::vector<double> fe, fs, fl, fre, frl;
  const double lo = fit_lo * r.sigma_peak, hi = fit_hi * r.sigma_peak;
  auto in_fit = [&](std::size_t i) {
    return w.eps[i] <= r.eps_peak && w.sig[i] >= lo && w.sig[i] <= hi;
  };
  std::size_t n_fast = 0;
  for (std::size_t i = 0; i < w.eps.size(); ++i)
    if (in_fit(i) && w.vel[i] == v_fast) ++n_fast;
  const double v_fit = n_fast >= 5 ? v_fast : v_slow;
  for (std::size_t i = 0; i < w.eps.size(); ++i)
    if (in_fit(i) && w.vel[i] == v_fit) {
      fe.push_back(w.eps[i]);
      fs.push_back(w.sig[i]);
      fl.push_back(w.lat[i]);
      fre.push_back(w.reps[i]);
      frl.push_back(w.rlat[i]);
    }
  r.v_fit = v_fit;
  r.E = slope(fe, fs);
  r.nu = -slope(fre, frl);     // lateral strain is compression positive: expansion < 0
  r.nu_walls = -slope(fe, fl);
}

/// DIR/plots/stress_strain.png of the test.
inline void plot_stress_strain(const rptdem::io::output_layout& out, double peak, double eps_at_peak) {
  rptdem::io::plot_spec f;
  f.csv = out.history_csv;
  f.png = out.plots_dir / "stress_strain.png";
  f.x_column = "axial_strain";
  f.x_label = "axial strain [%]";
  f.x_scale = 100.0;
  f.y.push_back({"axial_stress_Pa", "axial stress"});
  f.y_label = "stress [MPa]";
  f.y_scale = 1e-6;
  char title[96];
  std::snprintf(title, sizeof title, "short-term test: sigma_peak %.1f MPa at %.3f %%",
                peak * 1e-6, eps_at_peak * 100.0);
  f.title = title;
  rptdem::io::plot_png(f);
}

/// The short-term test on a copy of the installed sample s (its box b, `bonds` installed
/// bonds), writing its history to dir.
inline short_term_result short_term(sim_t s, box_t b, std::uint64_t bonds, double kappa,
                                    const rptdem::io::config& cfg, const std::filesystem::path& dir,
                                    rptdem::io::progress& prog) {
  namespace engine = rptdem::engine;
  const auto w0 = std::chrono::steady_clock::now();
  // The strength test runs RPT at DEM speed (kappa 1): it lasts under a second of lab time
  // and measures the strength without creep, not the hours a creep kappa would map it to.
  s.set_kappa(kappa);
  short_term_result r;
  r.ran = true;
  rptdem::io::output_layout out(dir);
  engine::recorder<sim_t> rec;
  add_columns(rec, b);
  // nu from the grains' own strain in the central region (a circle of 0.8 x the width,
  // engine::region_strain): the side walls are held by a light servo and lag the sample.
  const std::vector<rptdem::vec<Dim>> x0 = s.P.x;
  const rptdem::vec<Dim> centre = b.centre(s);
  const double region_r = 0.4 * std::min(b.size0.x(), b.size0.y());
  Eigen::Matrix2d region_eps = Eigen::Matrix2d::Zero();
  rec.add("region_axial_strain", [&region_eps](const sim_t&) { return region_eps(1, 1); });
  rec.add("region_lateral_strain", [&region_eps](const sim_t&) { return region_eps(0, 0); });
  // Quasi-static loading, cheaply: the platen runs at short.platen_velocity while the sample
  // is elastic and at short.v_slow once short.slow_after_broken of the bonds (at least one)
  // are broken. Damage is what the loading rate changes: at a constant speed the peak of the
  // quick sample is 102.7 MPa at 0.25 m/s, 86.7 at 0.05 and 84.5 at 0.02 (docs/ucmct.md),
  // while E is 40.0 +- 0.1 GPa at all three.
  // An R_u controller (the creep holds' rule) did not help: R_u sits at 3e-4 to 1e-3 at any
  // speed in the elastic part, so it held the platen at its floor there.
  const double v_fast = cfg.get<double>("short.platen_velocity");
  const double v_slow = std::min(v_fast, cfg.get<double>("short.v_slow"));
  const double slow_after =
      cfg.get<double>("short.slow_after_broken") * static_cast<double>(bonds);
  double v_now = v_fast;
  rec.add("platen_velocity_m_s", [&v_now](const sim_t&) { return v_now; });
  rec.open(out);
  rec.row(s);
  short_term_rows w;
  double peak = 0.0, eps_at_peak = 0.0, ru_at_peak = 0.0, v_at_peak = 0.0;
  std::uint64_t cracks_at_peak = 0;  // a failure peak breaks bonds; a wave crest does not
  const double drop = cfg.get<double>("short.post_peak_drop");
  const double max_strain = cfg.get<double>("short.max_strain");
  engine::protocol<sim_t> pr;
  engine::stage<sim_t> st;
  st.name = "short-term";
  st.axes.push_back({b.group[face_top], 1, engine::drive::velocity, -v_now});
  st.axes.push_back({b.group[face_bottom], 1, engine::drive::fixed});
  lateral_servo(st, b, cfg.get<double>("short.confinement"));
  const std::uint32_t top_group = b.group[face_top];
  st.on_step = [&](sim_t& x, double) {
    b.update_areas(x);
    const auto broken = static_cast<double>(x.broken_bonds());
    if (v_now != v_slow && broken >= std::max(1.0, slow_after)) {
      v_now = v_slow;
      x.group(top_group).axis.at(1).velocity = -v_now;
    }
  };
  st.check_every = 20;
  st.until = [&](sim_t& x) {
    const double e = b.strain(x, 1), q = b.stress(x, face_top);
    if (q > peak) {
      peak = q;
      eps_at_peak = e;
      ru_at_peak = x.unbalanced_ratio();
      v_at_peak = v_now;
      cracks_at_peak = x.broken_bonds();
    }
    return (e > eps_at_peak && q < (1.0 - drop) * peak && cracks_at_peak > 0) || e > max_strain;
  };
  pr.stages.push_back(st);
  const auto every = steps_key(cfg, "short.record_every");
  while (!pr.done()) {
    const bool ended = pr.advance(s);
    if (ended || s.step_count() % every == 0) {
      region_eps = engine::region_strain(s, x0, centre, region_r);
      rec.row(s);
      w.eps.push_back(b.strain(s, 1));
      w.sig.push_back(b.stress(s, face_top));
      w.lat.push_back(b.strain(s, 0));
      w.reps.push_back(region_eps(1, 1));
      w.rlat.push_back(region_eps(0, 0));
      w.vel.push_back(v_now);
      prog.update(progress_of(s, b, "short-term", std::min(1.0, w.eps.back() / max_strain)));
    }
  }
  rec.snapshot(s);
  r.sigma_peak = peak;
  r.eps_peak = eps_at_peak;
  r.ru_at_peak = ru_at_peak;
  r.v_at_peak = v_at_peak;
  r.t_lab_s = s.t_lab();
  fit_moduli(r, w, cfg.get<double>("short.fit_lo"), cfg.get<double>("short.fit_hi"), v_fast, v_slow);
  r.steps = s.step_count();
  plot_stress_strain(out, peak, eps_at_peak);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

}  // namespace ucmct
