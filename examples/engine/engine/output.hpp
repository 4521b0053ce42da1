// engine/output.hpp: the output contract of every engine run (--out DIR, io/output.hpp):
// history.csv (one row per record: clocks, energies, cracks, R_u, plus host columns with
// units in their names), vtk/ snapshots (particles with velocity, force, damage; contacts as
// lines with force, law and bond state) with .pvd series, summary.json, plots/.
#pragma once

#include "engine/measure.hpp"
#include "engine/simulation.hpp"

#include "io/history.hpp"
#include "io/output.hpp"
#include "io/plots.hpp"
#include "io/summary.hpp"
#include "io/vtk.hpp"

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rptdem::engine {

template <class Sim>
class recorder {
 public:
  using column_fn = std::function<double(const Sim&)>;

  /// Standard columns; add host columns (with units in the name) before open().
  recorder() {
    add("step", [](const Sim& s) { return static_cast<double>(s.step_count()); });
    add("t_mech_s", [](const Sim& s) { return s.t_mech(); });
    add("t_dem_s", [](const Sim& s) { return s.t_rpt(); });
    add("t_lab_h", [](const Sim& s) { return s.t_lab() / 3600.0; });
    add("dt_s", [](const Sim& s) { return s.dt(); });
    add("kinetic_J", [](const Sim& s) { return s.kinetic_energy(); });
    add("strain_energy_J", [](const Sim& s) { return s.energy().strain; });
    add("slip_energy_J", [](const Sim& s) { return s.energy().slip; });
    add("creep_energy_J", [](const Sim& s) { return s.energy().creep; });
    add("unbalanced_ratio", [](const Sim& s) { return s.unbalanced_ratio(); });
    add("contacts_active", [](const Sim& s) { return static_cast<double>(s.active_contacts()); });
    add("cracks_tension", [](const Sim& s) { return static_cast<double>(s.cracks_tension()); });
    add("cracks_shear", [](const Sim& s) { return static_cast<double>(s.cracks_shear()); });
  }

  void add(std::string name, column_fn f) {
    names_.push_back(std::move(name));
    fns_.push_back(std::move(f));
  }
  const std::vector<std::string>& columns() const { return names_; }

  /// Opens DIR's files; with resume_rows set, continues an existing history after a restart.
  void open(const io::output_layout& out, std::optional<std::size_t> resume_rows = {},
            double resume_time = 0.0) {
    lay_.emplace(out);
    if (resume_rows) {
      hist_.emplace(io::history_writer::resume(out.history_csv, names_, *resume_rows));
      try {
        pvd_p_.emplace(io::pvd_series::resume(out.vtk_dir / "particles.pvd", resume_time));
        pvd_c_.emplace(io::pvd_series::resume(out.vtk_dir / "contacts.pvd", resume_time));
      } catch (const io::io_error&) {
        pvd_p_.emplace(out.vtk_dir / "particles.pvd");
        pvd_c_.emplace(out.vtk_dir / "contacts.pvd");
      }
    } else {
      hist_.emplace(out.history_csv, names_);
      pvd_p_.emplace(out.vtk_dir / "particles.pvd");
      pvd_c_.emplace(out.vtk_dir / "contacts.pvd");
    }
  }

  void row(const Sim& s) {
    std::vector<double> v;
    v.reserve(fns_.size());
    for (const auto& f : fns_) v.push_back(f(s));
    hist_->row(v);
  }
  std::size_t rows() const { return hist_ ? hist_->rows_written() : 0; }

  /// Particle and contact snapshots at the current state (time stamp t_dem = t_RPT).
  void snapshot(Sim& s) {
    constexpr int D = Sim::dim;
    update_damage(s);
    char name[64];
    std::snprintf(name, sizeof name, "%09llu", static_cast<unsigned long long>(s.step_count()));
    const auto pts = io::flatten(s.P.x, D);
    io::polydata p(pts, D);
    p.add_point_scalar("radius", s.P.r);
    p.add_point_vector("velocity", io::flatten(s.P.v, D), D);
    p.add_point_vector("force", io::flatten(s.P.f, D), D);
    p.add_point_scalar("damage", s.P.damage);
    std::vector<std::int64_t> ids(s.P.id.begin(), s.P.id.end());
    p.add_point_scalar("id", std::span<const std::int64_t>(ids));
    const auto pf = lay_->vtk_dir / (std::string("particles_") + name + ".vtp");
    io::write_vtp(pf, p, io::vtk_encoding::binary);
    pvd_p_->add(s.t_rpt(), pf);

    std::vector<std::int64_t> lines;
    std::vector<double> force, fn, bonded;
    std::vector<std::int64_t> law;
    const auto contacts = s.contacts();
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const auto& k = contacts[c];
      if (!k.active && !k.keep) continue;
      if (k.image != domain<D>::no_shift) continue;  // periodic wrap: no line across the box
      lines.push_back(k.i);
      lines.push_back(k.j);
      const auto f = s.contact_force(c);
      for (int d = 0; d < D; ++d) force.push_back(f[d]);
      const auto b = s.branch(c);
      fn.push_back(b.norm() > 0.0 ? f.dot(b) / b.norm() : 0.0);
      law.push_back(k.h.model);
      const bond_counts bb = s.bonds(c);
      bonded.push_back(bb.installed > 0 ? static_cast<double>(bb.now) / bb.installed : 0.0);
    }
    auto c = io::lines_polydata(pts, D, lines);
    c.add_cell_vector("force", force, D);
    c.add_cell_scalar("normal_force", fn);
    c.add_cell_scalar("law", std::span<const std::int64_t>(law));
    c.add_cell_scalar("bonded_fraction", bonded);
    const auto cf = lay_->vtk_dir / (std::string("contacts_") + name + ".vtp");
    io::write_vtp(cf, c, io::vtk_encoding::binary);
    pvd_c_->add(s.t_rpt(), cf);
  }

  /// One PNG per (x, y-list) pair; never throws (io/plots.hpp).
  void plot(const std::string& file, const std::string& x, const std::string& xlabel,
            const std::vector<std::pair<std::string, std::string>>& ys, const std::string& ylabel,
            const std::vector<double>& marks = {}, double y_scale = 1.0, bool log_y = false) const {
    io::plot_spec f;
    f.csv = lay_->history_csv;
    f.png = lay_->plots_dir / file;
    f.x_column = x;
    f.x_label = xlabel;
    for (const auto& [col, lab] : ys) f.y.push_back({col, lab});
    f.y_label = ylabel;
    f.vlines = marks;
    f.y_scale = y_scale;
    f.log_y = log_y;
    io::plot_png(f);
  }

 private:
  std::vector<std::string> names_;
  std::vector<column_fn> fns_;
  std::optional<io::output_layout> lay_;
  std::optional<io::history_writer> hist_;
  std::optional<io::pvd_series> pvd_p_, pvd_c_;
};

}  // namespace rptdem::engine
