// creep_state.hpp: everything the creep phase and the summary carry from one step to the
// next: the results of the sample preparation and the short-term test, and the creep loop's
// own state. A checkpoint holds it through ONE field list (fields()), so the writer and the
// reader cannot get out of step; the restart compares the stored configuration first.
#pragma once

#include "short_term.hpp"
#include "specimen.hpp"
#include "stage_stats.hpp"

#include "engine/checkpoint.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "engine/rate_watch.hpp"
#include "engine/servo_watch.hpp"

#include "io/checkpoint.hpp"
#include "io/config.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace ucmct {

/// A wall clock that goes on over a restart: the time of the runs before it plus this one's.
struct wall_clock {
  double before = 0.0;  ///< wall time up to the checkpoint this run started from [s]
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  void start() { t0 = std::chrono::steady_clock::now(); }
  double elapsed() const {
    return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

/// The start and end of a creep stage in lab time, its first step and crack count, and the
/// onset of a dynamic collapse in its hold (engine/kappa_adapt.hpp), NaN if none.
struct stage_record {
  double t0, t_ramp, t_end;
  std::uint64_t steps0, cracks0;
  double t_collapse = std::nan("");       ///< collapse onset [h of lab time]
  double strain_collapse = std::nan("");  ///< axial strain at the onset [-]
};

}  // namespace ucmct

// The records the checkpoint stores as their bytes, proven free of padding bytes (so that
// equal states give equal files).
template <>
struct rptdem::io::padding_free<ucmct::stage_record>
    : no_padding<ucmct::stage_record, double, double, double, std::uint64_t, std::uint64_t,
                 double, double> {};
template <>
struct rptdem::io::padding_free<ucmct::sample_row>
    : no_padding<ucmct::sample_row, double, double, double, double> {};

namespace ucmct {

struct creep_state {
  // The sample preparation and the short-term test.
  box_t box;
  rptdem::engine::genesis_report genesis;
  rptdem::engine::install_report install;
  short_term_result short_term;
  double genesis_wall_s = 0.0;
  // The creep loop.
  std::vector<stage_record> stages;
  std::vector<sample_row> rows;  ///< (t, strain, stress, R_u) of the history rows
  std::vector<double> marks;     ///< stage starts [h], the plots' lines
  bool failed = false;
  std::string fail_reason;
  double fail_t_lab_h = std::nan("");
  double target_now = 0.0;  ///< the stage stress in force [Pa]
  int stage_now = 0;
  bool collapsed = false;   ///< the hold in force is collapsing now (history column)
  /// The on-line rate of the failure criterion (theory §5.6 4(i)), over 2 % of the stage.
  std::unique_ptr<rptdem::engine::rate_watch> watch;
  rptdem::engine::servo_watch servo{0.0, 0.0};  // criterion (ii), reset at each hold start
  wall_clock wall;        ///< the whole run
  wall_clock creep_wall;  ///< the creep phase
};

/// The state in archive order, for both directions (S is creep_state or const creep_state):
/// `a(x)` a plain field, `a.engine()` the simulation and the protocol position, `a.watch(w)`
/// the optional rate watch, `a.object(o)` a member with its own save/load, `a.clock(c)` a
/// wall clock (its elapsed time is stored; a restart goes on from it).
template <class S, class A>
void fields(S& c, A& a) {
  auto& st = c.short_term;
  a(st.sigma_peak); a(st.eps_peak); a(st.E); a(st.nu); a(st.ru_at_peak); a(st.nu_walls);
  a(st.v_at_peak); a(st.v_fit); a(st.t_lab_s); a(st.steps); a(st.wall_s); a(st.ran);
  auto& g = c.genesis;
  a(g.grains); a(g.porosity); a(g.steps); a(g.static_reached); a(g.stress_error);
  auto& in = c.install;
  a(in.candidates); a(in.lm); a(in.bonded); a(in.gapped); a(in.slit);
  a(c.genesis_wall_s);
  for (int k = 0; k < Dim; ++k) a(c.box.size0[k]);
  a.engine();
  a(c.stages); a(c.rows); a(c.marks); a(c.failed); a(c.fail_reason); a(c.fail_t_lab_h);
  a(c.target_now); a(c.stage_now); a(c.collapsed);
  a.watch(c.watch);
  a.object(c.servo);
  a.clock(c.wall); a.clock(c.creep_wall);
}

// Checkpoint of the creep phase: kind tag, and the layout of this program's payload around
// the engine's state (the file's host version is the engine's, which engine::load reads).
inline constexpr const char* checkpoint_kind = "rptdem-ucmct2d-creep";
// 2: rate_watch keeps above_since; 3: short-term speeds, rate_watch strain floor;
// 4: the servo criterion counts lab time below the stress, not steps; 5: rows keep the
// platen stress (the load-reached time of a stage); 6: rows keep R_u (the settled hold start);
// 7: the stored configuration names the kappas by the [kappa] keys; 8: the holds' collapse
// onset and the kappa controller's memory.
inline constexpr std::uint32_t payload_version = 8;

namespace detail {
template <class W>
struct saver {
  W& w;
  const sim_t& s;
  const rptdem::engine::protocol<sim_t>& pr;
  template <class T>
  void operator()(const T& x) { w.put(x); }
  void engine() { rptdem::engine::save(s, w); rptdem::engine::save(pr, w); }
  void watch(const std::unique_ptr<rptdem::engine::rate_watch>& x) {
    w.put(static_cast<std::uint8_t>(x ? 1 : 0));
    if (x) x->save(w);
  }
  template <class T>
  void object(const T& x) { x.save(w); }
  void clock(const wall_clock& c) { w.put(c.elapsed()); }
};
template <class R>
struct loader {
  R& r;
  sim_t& s;
  rptdem::engine::protocol<sim_t>& pr;
  template <class T>
  void operator()(T& x) { r.get(x); }
  void engine() { rptdem::engine::load(s, r); rptdem::engine::load(pr, r); }
  void watch(std::unique_ptr<rptdem::engine::rate_watch>& x) {
    if (r.template get<std::uint8_t>() == 0) return;
    x = std::make_unique<rptdem::engine::rate_watch>(0.0, 0.0);
    x->load(r);
  }
  template <class T>
  void object(T& x) { x.load(r); }
  void clock(wall_clock& c) { r.get(c.before); }
};
}  // namespace detail

/// Writes the creep phase's checkpoint (atomically, io/checkpoint.hpp): the configuration
/// (compared on restart), the history row count (the restart truncates history.csv to it),
/// then fields().
inline void save_checkpoint(const std::filesystem::path& file, const rptdem::io::config& cfg,
                            std::uint64_t history_rows, const creep_state& c, const sim_t& s,
                            const rptdem::engine::protocol<sim_t>& pr) {
  rptdem::io::checkpoint_writer w(checkpoint_kind, rptdem::engine::checkpoint_version);
  w.put(payload_version);
  w.put(cfg.to_toml());
  w.put(history_rows);
  detail::saver<rptdem::io::checkpoint_writer> a{w, s, pr};
  fields(c, a);
  w.commit(file);
}

/// Restores the creep phase from `file` into c, s and pr (whose stages the caller builds
/// afterwards, the same on both paths): the configuration is checked first, before any output
/// is touched; then the box without grains, then the stored state. Returns the history row
/// count of the checkpoint.
inline std::uint64_t load_checkpoint(const std::filesystem::path& file, const rptdem::io::config& cfg,
                                     creep_state& c, sim_t& s, rptdem::engine::protocol<sim_t>& pr) {
  namespace io = rptdem::io;
  const std::string name = "checkpoint '" + file.string() + "'";
  io::checkpoint_reader r(file, checkpoint_kind, rptdem::engine::checkpoint_version);
  if (const auto v = r.get<std::uint32_t>(); v != payload_version)
    throw io::checkpoint_error(
        name + ": rptdem_ucmct payload layout " + std::to_string(v) + ", this program reads " +
        std::to_string(payload_version) +
        (v < payload_version ? " (written by an older rptdem_ucmct, before the kappa "
                               "controller kept its memory); rerun from the start"
                             : ""));
  // Values are compared, not text or origins, so the run's own DIR/config.toml restarts it
  // too; checkpoint.* keys do not change results and are skipped.
  io::check_checkpoint_config(file, r.get_string(), cfg, {"checkpoint."});
  c.box = rptdem::engine::make_box(
      s, rptdem::vec<Dim>::Zero(),
      rptdem::vec<Dim>(cfg.get<double>("sample.width"), cfg.get<double>("sample.height")));
  s.prepare();  // validates the configured settings and laws (genesis does it on a fresh run)
  const auto rows = r.get<std::uint64_t>();
  detail::loader<io::checkpoint_reader> a{r, s, pr};
  fields(c, a);
  r.expect_end();
  return rows;
}

}  // namespace ucmct
