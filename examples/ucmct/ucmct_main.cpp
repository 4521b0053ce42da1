// rptdem_ucmct: the paper's first case, the uniaxial compression multistage creep test on
// slate (physics.md 6(a); protocol 5.6; clocks 1.6.5 / 1.6.8; acceptance 7.2), on the
// example engine. One genesis + hybrid LM/FJ installation; a copy of the installed sample
// runs the short-term test (platen fast while elastic, slow near the peak) that measures
// sigma_peak, E and nu; the original then runs the creep stages at fractions of that
// measured sigma_peak, each a ramp plus a hold of creep.stage_lab_h of lab time, stopping at
// creep failure.
//   rptdem_ucmct --config examples/ucmct/ucmct.toml --preset quick --out out/ucmct_quick
// A killed run resumes from its last creep checkpoint (DIR/restart.ckpt) with the same options
// plus --restart out/ucmct_quick/restart.ckpt.
// Outputs (docs/engine.md contract): DIR/history.csv (creep), DIR/short_term/history.csv,
// DIR/summary.json, DIR/config.toml, DIR/creep_rate.csv, DIR/vtk/, DIR/plots/*.png.
#include "stage_stats.hpp"
#include "ucmct_schema.hpp"

#include "engine/box.hpp"
#include "engine/checkpoint.hpp"
#include "engine/driver_config.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "engine/measure.hpp"
#include "engine/output.hpp"
#include "engine/protocol.hpp"
#include "engine/rate_watch.hpp"
#include "engine/servo_watch.hpp"

#include "io/checkpoint.hpp"
#include "io/cli.hpp"
#include "io/files.hpp"
#include "io/history.hpp"
#include "io/plots.hpp"
#include "io/progress.hpp"

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

using namespace rptdem;

namespace {

constexpr int Dim = 2;
using sim_t = engine::simulation<Dim, linear_model<Dim>, flat_joint_model<2, 2>>;
// Face order of engine::box: x-, x+, y-, y+.
constexpr int face_bottom = 2, face_top = 3;

/// Lateral faces under a light servo: near-free faces whose walls still follow the sample,
/// so the lateral strain (and nu) is measured from their positions.
void lateral_servo(engine::stage<sim_t>& st, const engine::box<Dim>& b, double conf) {
  for (int f = 0; f < 2; ++f) {
    engine::axis_setting a;
    a.group = b.group[f];
    a.axis = 0;
    a.target = conf;
    a.v_max = 1.0;
    st.axes.push_back(a);
  }
}

void add_columns(engine::recorder<sim_t>& rec, const engine::box<Dim>& b) {
  rec.add("axial_strain", [&b](const sim_t& x) { return b.strain(x, 1); });
  rec.add("axial_stress_Pa", [&b](const sim_t& x) { return b.stress(x, face_top); });
  rec.add("lateral_strain", [&b](const sim_t& x) { return b.strain(x, 0); });
  rec.add("lateral_stress_Pa", [&b](const sim_t& x) { return b.axis_stress(x, 0); });
  rec.add("cracks_total", [](const sim_t& x) {
    return static_cast<double>(x.broken_bonds());
  });
}

/// Least-squares slope of y on x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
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

/// The short-term test on a copy of the installed sample (issue 5 item 2).
short_term_result short_term(sim_t s, engine::box<Dim> b, std::uint64_t bonds,
                             const io::config& cfg, const std::filesystem::path& dir,
                             io::progress& prog) {
  const auto w0 = std::chrono::steady_clock::now();
  // The strength test runs RPT at DEM speed (kappa 1): it lasts under a second of lab time
  // and measures the strength without creep, not the hours a creep kappa would map it to.
  s.set_kappa(cfg.get<double>("short.kappa"));
  s.prepare();
  short_term_result r;
  r.ran = true;
  io::output_layout out(dir);
  engine::recorder<sim_t> rec;
  add_columns(rec, b);
  // nu from the grains' own strain in the central region (a circle of 0.8 x the width,
  // engine::region_strain): the side walls are held by a light servo and lag the sample.
  const std::vector<vec<Dim>> x0 = s.P.x;
  const vec<Dim> centre = b.centre(s);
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
  std::vector<double> eps, sig, lat, reps, rlat, vel;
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
      x.groups.at(top_group).axis.at(1).velocity = -v_now;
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
  const auto every = static_cast<std::uint64_t>(cfg.get<std::int64_t>("short.record_every"));
  while (!pr.done()) {
    const bool ended = pr.advance(s);
    if (ended || s.step_count % every == 0) {
      region_eps = engine::region_strain(s, x0, centre, region_r);
      rec.row(s);
      eps.push_back(b.strain(s, 1));
      sig.push_back(b.stress(s, face_top));
      lat.push_back(b.strain(s, 0));
      reps.push_back(region_eps(1, 1));
      rlat.push_back(region_eps(0, 0));
      vel.push_back(v_now);
      prog.update({.stage = "short-term", .fraction = std::min(1.0, eps.back() / max_strain),
                   .strain = eps.back(),
                   .broken_bonds = static_cast<std::int64_t>(s.broken_bonds()),
                   .step = static_cast<std::int64_t>(s.step_count)});
    }
  }
  rec.snapshot(s);
  r.sigma_peak = peak;
  r.eps_peak = eps_at_peak;
  r.ru_at_peak = ru_at_peak;
  r.v_at_peak = v_at_peak;
  r.t_lab_s = s.t_lab();
  // Moduli from the pre-peak rows between fit_lo and fit_hi of sigma_peak.
  // The rows of one platen speed only: the switch to the slow speed sheds the fast part's
  // inertial overstress, a kink that a fit across it reads as a 3 % softer modulus. The fast
  // rows if at least 5 lie in the range, else the slow ones.
  std::vector<double> fe, fs, fl, fre, frl;
  const double lo = cfg.get<double>("short.fit_lo") * peak, hi = cfg.get<double>("short.fit_hi") * peak;
  auto in_fit = [&](std::size_t i) {
    return eps[i] <= eps_at_peak && sig[i] >= lo && sig[i] <= hi;
  };
  std::size_t n_fast = 0;
  for (std::size_t i = 0; i < eps.size(); ++i)
    if (in_fit(i) && vel[i] == v_fast) ++n_fast;
  const double v_fit = n_fast >= 5 ? v_fast : v_slow;
  for (std::size_t i = 0; i < eps.size(); ++i)
    if (in_fit(i) && vel[i] == v_fit) {
      fe.push_back(eps[i]);
      fs.push_back(sig[i]);
      fl.push_back(lat[i]);
      fre.push_back(reps[i]);
      frl.push_back(rlat[i]);
    }
  r.v_fit = v_fit;
  r.E = slope(fe, fs);
  r.nu = -slope(fre, frl);     // lateral strain is compression positive: expansion < 0
  r.nu_walls = -slope(fe, fl);
  r.steps = s.step_count;
  {
    io::plot_spec f;
    f.csv = out.history_csv;
    f.png = out.plots_dir / "stress_strain.png";
    f.x_column = "axial_strain";
    f.x_label = "axial strain [%]";
    f.x_scale = 100.0;
    f.y.push_back({"axial_stress_Pa", "axial stress"});
    f.y_label = "stress [MPa]";
    f.y_scale = 1e-6;
    char title[96];
    std::snprintf(title, sizeof title, "short-term test: sigma_peak %.1f MPa at %.3f %%", peak * 1e-6,
                  eps_at_peak * 100.0);
    f.title = title;
    io::plot_png(f);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

/// The start and end of a creep stage in lab time and its first step and crack count.
struct stage_record {
  double t0, t_ramp, t_end;
  std::uint64_t steps0, cracks0;
};

// Checkpoint of the creep phase: kind tag, and the layout of this program's payload around
// the engine's state (the file's host version is the engine's, which engine::load reads).
constexpr const char* checkpoint_kind = "rptdem-ucmct2d-creep";
// 2: rate_watch keeps above_since; 3: short-term speeds, rate_watch strain floor;
// 4: the servo criterion counts lab time below the stress, not steps; 5: rows keep the
// platen stress (the load-reached time of a stage); 6: rows keep R_u (the settled hold start).
constexpr std::uint32_t ucmct_payload_version = 6;
constexpr int exit_stopped = 3;  ///< checkpoint.stop_after reached (a testing aid)

/// The first key whose value differs between the configuration stored in a checkpoint and
/// this run's, as a sentence; "" if none. Values are compared, not origins, so the run's own
/// DIR/config.toml restarts it too; checkpoint.* keys do not change results and are skipped.
std::string config_difference(const io::config& stored, const io::config& now) {
  for (const auto& k : now.keys().keys()) {
    if (k.key.starts_with("checkpoint.")) continue;
    if (stored.raw(k.key) != now.raw(k.key))
      return "key '" + k.key + "' is " + io::to_toml_literal(stored.raw(k.key)) + " there and " +
             io::to_toml_literal(now.raw(k.key)) + " here (from " + now.origin(k.key) + ")";
  }
  return "";
}

int run(const io::config& cfg, const io::cli_options& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  sim_t s;
  engine::configure_from(s, cfg);
  io::output_layout out(opt.out_dir);
  io::progress prog(io::progress::options{.quiet = opt.quiet});

  // Everything the creep loop and the summary need from genesis and the short-term test,
  // and the loop's own state: fresh from the sample preparation, or from a checkpoint.
  engine::box<Dim> b;
  engine::genesis_report gr;
  engine::install_report ir;
  short_term_result st;
  double genesis_wall = 0.0;
  bool failed = false;
  std::string fail_reason;
  double fail_t_lab_h = std::nan("");
  engine::servo_watch servo(0.0, 0.0);  // criterion (ii), reset at each hold start
  double target_now = 0.0;
  int stage_now = 0;
  // The on-line rate of the failure criterion 5.6 4(i), over 2 % of the stage (physics.md 7).
  std::unique_ptr<engine::rate_watch> watch;
  std::vector<stage_record> sr;
  std::vector<ucmct::sample_row> rows;
  std::vector<double> marks;
  engine::protocol<sim_t> pr;  // its stages are built below, the same on both paths
  std::size_t rows_at_checkpoint = 0;
  double wall_before = 0.0, creep_wall_before = 0.0;  // wall time of the runs before a restart
  // One list of fields for the writer and the reader, so they cannot get out of step.
  auto sample_fields = [&](auto&& f) {
    f(st.sigma_peak); f(st.eps_peak); f(st.E); f(st.nu); f(st.ru_at_peak); f(st.nu_walls);
    f(st.v_at_peak); f(st.v_fit); f(st.t_lab_s); f(st.steps); f(st.wall_s); f(st.ran);
    f(gr.grains); f(gr.porosity); f(gr.steps); f(gr.static_reached); f(gr.stress_error);
    f(ir.candidates); f(ir.lm); f(ir.bonded); f(ir.gapped); f(ir.slit);
    f(genesis_wall);
    for (int a = 0; a < Dim; ++a) f(b.size0[a]);
  };
  auto loop_fields = [&](auto&& f) {
    f(sr); f(rows); f(marks); f(failed); f(fail_reason); f(fail_t_lab_h); f(target_now);
    f(stage_now);
  };

  if (!opt.restart.empty()) {
    // The creep phase from a checkpoint: same configuration (checked first, before any
    // output is touched), the box without grains, then the stored state. Genesis and the
    // short-term test are not re-run: their results are in the checkpoint.
    const std::string file = opt.restart.string();
    io::checkpoint_reader r(opt.restart, checkpoint_kind, engine::checkpoint_version);
    if (r.get<std::uint32_t>() != ucmct_payload_version)
      throw io::checkpoint_error("checkpoint '" + file + "': unknown rptdem_ucmct payload layout");
    io::config stored(cfg.keys());
    stored.apply_toml(r.get_string(), "checkpoint '" + file + "'");
    if (const auto d = config_difference(stored, cfg); !d.empty())
      throw io::checkpoint_error("checkpoint '" + file +
                                 "' was written with another configuration: " + d +
                                 "; restart with the run's own options (or --config DIR/config.toml)");
    b = engine::make_box(s, vec<Dim>::Zero(),
                         vec<Dim>(cfg.get<double>("sample.width"), cfg.get<double>("sample.height")));
    s.prepare();
    rows_at_checkpoint = r.get<std::uint64_t>();
    sample_fields([&r](auto& v) { r.get(v); });
    engine::load(s, r);
    engine::load(pr, r);
    loop_fields([&r](auto& v) { r.get(v); });
    if (r.get<std::uint8_t>() != 0) {
      watch = std::make_unique<engine::rate_watch>(0.0, 0.0);
      watch->load(r);
    }
    servo.load(r);
    r.get(wall_before);
    r.get(creep_wall_before);
    r.expect_end();
    io::write_text_file(out.config_toml, cfg.to_toml());
    prog.message("restarted from " + file + " at step " + std::to_string(s.step_count) + ", t_lab " +
                 io::format_double(s.t_lab() / 3600.0) + " h");
  } else {
    io::write_text_file(out.config_toml, cfg.to_toml());
    auto g = engine::genesis_from<Dim>(
        cfg, vec<Dim>(cfg.get<double>("sample.width"), cfg.get<double>("sample.height")));
    // The expansion leaves tens of MPa in the box; the walls must be free to relieve it
    // before the bonds are installed (else the sample is bonded under a locked-in stress).
    g.servo_v_max = cfg.get<double>("sample.servo_v_max");
    prog.update({.stage = "genesis", .step = 0});
    // Genesis is preparation: its RPT clock must not depend on the creep kappa, so that runs
    // differing only in host.kappa start from the same bonded sample (kappa convergence).
    s.set_kappa(cfg.get<double>("sample.kappa"));
    gr = engine::radius_expansion(s, g, b);
    const auto in = engine::install_from(cfg);
    ir = engine::install_hybrid<1>(s, in);
    s.compute_forces();
    b.size0 = b.size(s);  // strains of the tests are measured from the installed sample
    // The clocks of the tests start here: genesis is sample preparation, not lab time.
    s.t_mech = 0.0;
    s.t_rpt = 0.0;
    s.set_kappa(cfg.get<double>("host.kappa"));
    s.prepare();
    genesis_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    prog.message("genesis: " + std::to_string(gr.grains) + " grains, porosity " +
                 io::format_double(gr.porosity) + ", " + std::to_string(ir.candidates) +
                 " contacts installed (" + std::to_string(ir.lm) + " LM), dt " +
                 io::format_double(s.dt) + " s");

    // Short-term test on a copy, so the creep stages start from the same installed sample.
    if (cfg.get<bool>("short.run")) {
      st = short_term(s, b, ir.bonded, cfg, out.root / "short_term", prog);
      prog.message("short-term: sigma_peak " + io::format_double(st.sigma_peak * 1e-6) + " MPa at " +
                   io::format_double(st.eps_peak * 100) + " %, E " + io::format_double(st.E * 1e-9) +
                   " GPa, nu " + io::format_double(st.nu));
    } else {
      st.sigma_peak = cfg.get<double>("creep.peak_override");
      st.eps_peak = cfg.get<double>("creep.peak_strain_override");
      if (!(st.sigma_peak > 0.0))
        throw io::config_error("creep.peak_override", "config",
                               "creep.peak_override must be > 0 when short.run = false");
    }
  }

  // Creep stages (physics.md 5.6 steps 3-4).
  const auto ratios = cfg.get<std::vector<double>>("creep.ratios");
  const double stage_s = cfg.get<double>("creep.stage_lab_h") * 3600.0;
  const double conf = cfg.get<double>("creep.confinement");
  const double fail_strain = cfg.get<double>("creep.fail_strain_factor") * st.eps_peak;
  const double fail_ratio = cfg.get<double>("creep.fail_stress_ratio");
  const double fail_share = cfg.get<double>("creep.fail_stress_share");
  const double fail_rate = cfg.get<double>("creep.fail_rate_factor");
  const double fail_rate_strain = cfg.get<double>("creep.fail_rate_min_strain");
  const auto extend = cfg.get<std::int64_t>("creep.last_stage_extend");
  const double kappa_hold = cfg.get<double>("host.kappa");
  const double servo_tol = cfg.get<double>("creep.adapt_servo_tol");
  const double load_on_tol = cfg.get<double>("creep.load_on_tol");
  const double static_ratio = cfg.get<double>("creep.static_ratio");

  engine::recorder<sim_t> rec;
  rec.add("stage", [&stage_now](const sim_t&) { return static_cast<double>(stage_now); });
  add_columns(rec, b);
  rec.add("stress_target_Pa", [&target_now](const sim_t&) { return target_now; });
  rec.add("failed", [&failed](const sim_t&) { return failed ? 1.0 : 0.0; });
  rec.add("kappa", [](const sim_t& x) { return x.kappa(); });
  if (opt.restart.empty()) {
    rec.open(out);
    rec.row(s);
    rec.snapshot(s);
  } else {
    rec.open(out, rows_at_checkpoint, s.t_rpt);  // drops the rows written after the checkpoint
  }

  // Each stage is a load step (a servo ramp at the small kappa creep.ramp_kappa and a constant
  // loading rate, creep.ramp_steps per 0.1 sigma_peak: the lab applies a load step in minutes,
  // and the ramp must stay quasi-static) and a hold of creep.stage_lab_h. The hold adapts
  // kappa within [creep.kappa_min, host.kappa]: down while the assembly is not quasi-static
  // (physics.md 5.6 item 5: R_u above creep.adapt_ru, or the platen stress off its target by
  // more than creep.adapt_servo_tol, 5.4), up again while it is well inside both limits.
  const double kappa_ramp = cfg.get<double>("creep.ramp_kappa");
  const auto ramp_steps = static_cast<std::uint64_t>(cfg.get<std::int64_t>("creep.ramp_steps"));
  engine::kappa_adapt<sim_t> adapt;
  adapt.kappa_max = kappa_hold;
  adapt.kappa_min = std::min(kappa_hold, cfg.get<double>("creep.kappa_min"));
  adapt.every = static_cast<std::uint64_t>(cfg.get<std::int64_t>("creep.adapt_every"));
  // The lag cap (engine/kappa_adapt.hpp): the assembly follows a change within a few P-wave
  // transits of the specimen height, the wave speed from the contact modulus and the grain
  // density (the time step's own scaling).
  adapt.lag_fraction = cfg.get<double>("creep.lag_fraction");
  {
    const double rho = cfg.get<double>("sample.density") * cfg.get<double>("host.density_scale");
    const double c_p = std::sqrt(cfg.get<double>("fj.emod") / rho);  // [m/s]
    adapt.relax_time =
        cfg.get<double>("creep.relax_transits") * cfg.get<double>("sample.height") / c_p;
  }
  {
    const double ru_max = cfg.get<double>("creep.adapt_ru");
    adapt.utilisation = [&b, &target_now, ru_max, servo_tol](const sim_t& x) {
      const double err = std::fabs(b.stress(x, face_top) - target_now) / target_now;
      return std::max(x.unbalanced_ratio() / ru_max, err / servo_tol);
    };
  }
  double prev_target = conf;
  for (std::size_t k = 0; k < ratios.size(); ++k) {
    const double ext = k + 1 == ratios.size() ? static_cast<double>(extend) : 1.0;
    const double tgt = ratios[k] * st.sigma_peak;
    engine::stage<sim_t> l;
    l.name = "load " + std::to_string(k + 1) + "/" + std::to_string(ratios.size());
    const double tenths = std::fabs(tgt - prev_target) / (0.1 * st.sigma_peak);
    prev_target = tgt;
    l.steps = static_cast<std::uint64_t>(std::ceil(static_cast<double>(ramp_steps) * std::max(1.0, tenths)));
    engine::axis_setting top{b.group[face_top], 1};
    top.target = tgt;
    top.ramp_fraction = 0.8;  // then hold the target for the last fifth of the load step
    top.v_max = cfg.get<double>("creep.servo_v_max");
    l.axes.push_back(top);
    l.axes.push_back({b.group[face_bottom], 1, engine::drive::fixed});
    lateral_servo(l, b, conf);
    l.on_start = [&, tgt, k, kappa_ramp](sim_t& x) {
      target_now = tgt;
      stage_now = static_cast<int>(k);
      x.set_kappa(kappa_ramp);
      x.prepare();
    };
    l.on_step = [&b](sim_t& x, double) { b.update_areas(x); };
    pr.stages.push_back(l);

    engine::stage<sim_t> c = l;
    c.name = "creep " + std::to_string(k + 1) + "/" + std::to_string(ratios.size());
    c.steps = 0;
    c.duration_lab = stage_s * ext;
    c.axes[0].ramp_fraction = 0.0;
    c.adapt = adapt;
    c.on_start = [&, stage_s, ext](sim_t& x) {
      // The hold continues at the ramp's kappa and the controller raises it as far as the
      // assembly stays quasi-static: the fastest creep of a stage is at its start.
      x.set_kappa(std::max(kappa_ramp, adapt.kappa_min));
      x.prepare();
      servo = engine::servo_watch(fail_ratio, fail_share * stage_s * ext);
      watch = std::make_unique<engine::rate_watch>(0.02 * stage_s * ext / 3600.0, fail_rate,
                                                   fail_rate_strain);
    };
    c.check_every = 50;
    c.until = [&, tgt, ext](sim_t& x) {
      const double e = b.strain(x, 1), q = b.stress(x, face_top);
      const bool lost_load = servo.add(x.t_lab(), q, tgt);
      const bool runaway = watch->add(x.t_lab() / 3600.0, e);
      if (e > fail_strain) fail_reason = "strain > " + io::format_double(fail_strain);
      else if (runaway)
        fail_reason = "strain rate " + io::format_double(watch->rate()) + " /h > " +
                      io::format_double(fail_rate) + " x the stage minimum and rising";
      else if (lost_load)
        fail_reason = "servo cannot hold the stage stress";
      if (fail_reason.empty()) return false;
      failed = true;
      fail_t_lab_h = x.t_lab() / 3600.0;
      return true;
    };
    pr.stages.push_back(c);
  }

  const auto every = static_cast<std::uint64_t>(cfg.get<std::int64_t>("output.record_every"));
  const auto ck_every = static_cast<std::uint64_t>(cfg.get<std::int64_t>("checkpoint.every"));
  const auto ck_stop = static_cast<std::uint64_t>(cfg.get<std::int64_t>("checkpoint.stop_after"));
  std::uint64_t ck_written = 0;
  const auto creep_w0 = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // The creep phase only: the config (compared on restart), the history row count (the
  // restart truncates history.csv to it), the sample and short-term results, the engine
  // state, the protocol position, the loop state. Committed atomically (io/checkpoint.hpp).
  auto checkpoint = [&]() {
    io::checkpoint_writer w(checkpoint_kind, engine::checkpoint_version);
    w.put(ucmct_payload_version);
    w.put(cfg.to_toml());
    w.put(static_cast<std::uint64_t>(rec.rows()));
    sample_fields([&w](auto& v) { w.put(v); });
    engine::save(s, w);
    engine::save(pr, w);
    loop_fields([&w](auto& v) { w.put(v); });
    w.put(static_cast<std::uint8_t>(watch ? 1 : 0));
    if (watch) watch->save(w);
    servo.save(w);
    w.put(wall_before + since(wall0));
    w.put(creep_wall_before + since(creep_w0));
    w.commit(out.checkpoint);
  };
  while (!pr.done() && !failed) {
    const bool loading = pr.index % 2 == 0;
    if (!pr.started && loading) {
      const double t0 = s.t_lab() / 3600.0;
      sr.push_back({t0, t0, 0.0, s.step_count, s.broken_bonds()});
      marks.push_back(t0);
    }
    const bool ended = pr.advance(s);
    if (ended && loading) sr.back().t_ramp = s.t_lab() / 3600.0;
    if (ended || s.step_count % every == 0) {
      rec.row(s);
      rows.push_back({s.t_lab() / 3600.0, b.strain(s, 1), b.stress(s, face_top),
                      s.unbalanced_ratio()});
      prog.update({.stage = pr.done() ? "done" : pr.stages[ended ? pr.index - 1 : pr.index].name,
                   .fraction = ended ? 1.0 : pr.fraction(s), .strain = b.strain(s, 1),
                   .broken_bonds = static_cast<std::int64_t>(s.broken_bonds()),
                   .step = static_cast<std::int64_t>(s.step_count)});
    }
    if (ended && !loading) {
      sr.back().t_end = s.t_lab() / 3600.0;
      rec.snapshot(s);  // stage end (or failure)
    }
    // At every stage end (load step and hold) and every checkpoint.every steps.
    if (ended || (ck_every && s.step_count % ck_every == 0)) {
      checkpoint();
      if (ck_stop && ++ck_written == ck_stop) {
        prog.message("stopped after checkpoint " + std::to_string(ck_written) + " at step " +
                     std::to_string(s.step_count) + " (checkpoint.stop_after)");
        return exit_stopped;
      }
    }
  }
  prog.finish({.stage = "done", .fraction = 1.0, .strain = b.strain(s, 1),
               .broken_bonds = static_cast<std::int64_t>(s.broken_bonds()),
               .step = static_cast<std::int64_t>(s.step_count)});
  const double creep_wall = creep_wall_before + since(creep_w0);

  // Per-stage numbers and the smoothed rate history.
  nlohmann::json stages = nlohmann::json::array();
  std::vector<std::vector<double>> rate_rows;
  for (std::size_t k = 0; k < sr.size(); ++k) {
    const auto& r = sr[k];
    std::vector<ucmct::sample_row> mine;
    for (const auto& p : rows)
      if (p.t >= r.t0 - 1e-12 && p.t <= r.t_end + 1e-12) mine.push_back(p);
    // The load is on once the platen stress is within creep.load_on_tol of the stage stress;
    // the hold starts once the specimen has settled under it (R_u <= creep.static_ratio):
    // instantaneous strain before, creep strain after.
    const double t_load = ucmct::load_reached(mine, r.t0, r.t_ramp, ratios[k] * st.sigma_peak,
                                              load_on_tol);
    const double t_settled = ucmct::settled(mine, t_load, r.t_end, static_ratio);
    const bool hold_settled = !std::isnan(t_settled);
    const double t_hold = hold_settled ? t_settled : t_load;
    const auto n = ucmct::stage_summary(mine, r.t0, t_hold, r.t_end);
    for (const auto& p : ucmct::smoothed_rate(mine, t_hold, r.t_end, 0.05 * (r.t_end - t_hold)))
      rate_rows.push_back({static_cast<double>(k), p.t, p.strain});
    const bool last = k + 1 == sr.size();
    const std::uint64_t cracks_end = last ? s.broken_bonds() : sr[k + 1].cracks0;
    stages.push_back({{"stage", k},
                      {"stress_ratio", ratios[k]},
                      {"stress_Pa", ratios[k] * st.sigma_peak},
                      {"t_lab_start_h", r.t0},
                      {"duration_lab_h", r.t_end - r.t0},
                      {"load_step_lab_h", r.t_ramp - r.t0},
                      {"load_reached_lab_h", t_load - r.t0},
                      {"hold_start_lab_h", t_hold - r.t0},
                      {"hold_settled", hold_settled},
                      {"settling_strain", ucmct::interpolate(mine, t_hold) -
                                              ucmct::interpolate(mine, t_load)},
                      {"instantaneous_strain", n.instantaneous_strain},
                      {"creep_strain", n.creep_strain},
                      {"min_strain_rate_per_h", n.min_rate_per_h},
                      {"t_min_rate_h", n.t_min_rate_h},
                      {"cracks", cracks_end - r.cracks0},
                      {"steps", (last ? s.step_count : sr[k + 1].steps0) - r.steps0},
                      {"failed", last && failed}});
  }
  {  // the same numbers as a table, for scripts (scripts/*.sh)
    io::history_writer sw(out.root / "stages.csv",
                          {"stage", "stress_ratio", "stress_Pa", "duration_lab_h", "instantaneous_strain",
                           "creep_strain", "min_strain_rate_per_h", "cracks", "failed"});
    for (const auto& x : stages)
      sw.row({x["stage"].get<double>(), x["stress_ratio"].get<double>(), x["stress_Pa"].get<double>(),
              x["duration_lab_h"].get<double>(), x["instantaneous_strain"].get<double>(),
              x["creep_strain"].get<double>(), x["min_strain_rate_per_h"].get<double>(),
              x["cracks"].get<double>(), x["failed"].get<bool>() ? 1.0 : 0.0});
  }
  io::history_writer rw(out.root / "creep_rate.csv", {"stage", "t_lab_h", "strain_rate_per_h"});
  for (const auto& v : rate_rows) rw.row(v);

  // Plots (issue 5 item 5).
  rec.plot("axial_strain_vs_lab_time.png", "t_lab_h", "t_lab [h]", {{"axial_strain", "axial"},
           {"lateral_strain", "lateral"}}, "strain [%]", marks, 100.0);
  rec.plot("cracks_vs_lab_time.png", "t_lab_h", "t_lab [h]",
           {{"cracks_tension", "tension"}, {"cracks_shear", "shear"}, {"cracks_total", "total"}},
           "cracks [-]", marks);
  rec.plot("axial_stress_vs_lab_time.png", "t_lab_h", "t_lab [h]",
           {{"axial_stress_Pa", "axial"}, {"stress_target_Pa", "target"}}, "stress [MPa]", marks, 1e-6);
  rec.plot("unbalanced_ratio.png", "t_lab_h", "t_lab [h]", {{"unbalanced_ratio", "R_u"}}, "R_u [-]",
           marks, 1.0, true);
  {
    io::plot_spec f;
    f.csv = out.root / "creep_rate.csv";
    f.png = out.plots_dir / "strain_rate_vs_lab_time.png";
    f.x_column = "t_lab_h";
    f.x_label = "t_lab [h]";
    f.y.push_back({"strain_rate_per_h", "smoothed axial strain rate"});
    f.y_label = "axial strain rate [1/h]";
    f.log_y = true;
    f.vlines = marks;
    io::plot_png(f);
  }

  nlohmann::json j;
  j["case"] = "ucmct";
  j["dim"] = Dim;
  j["grains"] = s.P.size();
  j["genesis"] = {{"porosity", gr.porosity}, {"steps", gr.steps}, {"static", gr.static_reached},
                  {"stress_error", gr.stress_error},
                  {"wall_time_s", genesis_wall}};
  j["installation"] = {{"candidates", ir.candidates}, {"lm", ir.lm}, {"bonded", ir.bonded},
                       {"slit", ir.slit}, {"gapped", ir.gapped}};
  j["short_term"] = {{"ran", st.ran},
                     {"sigma_peak_Pa", st.sigma_peak},
                     {"strain_at_peak", st.eps_peak},
                     {"young_modulus_Pa", st.E},
                     {"poisson_ratio", st.nu},
                     {"poisson_ratio_walls", st.nu_walls},
                     {"unbalanced_ratio_at_peak", st.ru_at_peak},
                     {"platen_velocity_at_peak_m_s", st.v_at_peak},
                     {"platen_velocity_of_modulus_fit_m_s", st.v_fit},
                     {"lab_duration_s", st.t_lab_s},
                     {"steps", st.steps},
                     {"wall_time_s", st.wall_s}};
  j["time_map"] = {{"kappa", kappa_hold},
                   {"kappa_ramp", kappa_ramp},
                   {"kappa_short_term", cfg.get<double>("short.kappa")},
                   {"lab_map_t_lab_over_t_rpt", s.settings.lab_map},
                   {"t_rpt_per_stage_s", stage_s / s.settings.lab_map},
                   {"dt_s", s.dt}};
  j["stages"] = stages;
  j["failed"] = failed;
  j["failure_reason"] = fail_reason;
  j["failure_t_lab_h"] = failed ? nlohmann::json(fail_t_lab_h) : nlohmann::json(nullptr);
  j["failure_stage"] = failed ? nlohmann::json(sr.size() - 1) : nlohmann::json(nullptr);
  j["steps"] = s.step_count;
  j["cracks_tension"] = s.cracks_tension;
  j["cracks_shear"] = s.cracks_shear;
  j["creep_wall_time_s"] = creep_wall;
  j["wall_time_s"] = wall_before + since(wall0);  // after a restart: up to the checkpoint + this run
  j["threads"] = omp_get_max_threads();
  j["config"] = io::to_json(cfg);
  io::write_summary(out.summary_json, j);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto schema = ucmct::make_schema();
  return io::run_cli(argc, argv,
                     {.program = "rptdem_ucmct",
                      .description = "UCMCT on slate (physics.md 6(a)): genesis, "
                                     "short-term test, multistage creep to failure.",
                      .default_out = "out/ucmct",
                      .keys = &schema},
                     [](const io::config& cfg, const io::cli_options& opt) {
                       omp_set_num_threads(opt.threads > 0 ? opt.threads
                                                           : static_cast<int>(cfg.get<std::int64_t>(
                                                                 "output.threads_hint")));
                       return run(cfg, opt);
                     });
}
