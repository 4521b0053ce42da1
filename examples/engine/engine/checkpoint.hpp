// engine/checkpoint.hpp: the complete dynamic state of a simulation (and of its protocol
// position) into a checkpoint archive and back, so a restarted run continues bit for bit.
// The archive is any writer/reader with put(T)/put(vector<T>)/get(...) of trivially
// copyable data (io/checkpoint.hpp: versioned, checksummed, atomic). Settings, law params
// and the stage list are not stored: the host rebuilds them from its config (the driver
// stores the resolved config in the checkpoint too), then calls load().
#pragma once

#include "engine/protocol.hpp"
#include "engine/simulation.hpp"

#include <cstdint>
#include <vector>

namespace rptdem::engine {

inline constexpr std::uint32_t checkpoint_version = 2;  // 2: adaptive kappa state

namespace detail {
template <class T>
std::vector<double> flat(const std::vector<T>& v) {
  std::vector<double> out;
  if constexpr (std::is_same_v<T, double>) {
    return v;
  } else {
    constexpr int n = T::RowsAtCompileTime;
    out.reserve(v.size() * n);
    for (const auto& e : v)
      for (int k = 0; k < n; ++k) out.push_back(e[k]);
    return out;
  }
}
template <class T>
void unflat(const std::vector<double>& f, std::vector<T>& v) {
  if constexpr (std::is_same_v<T, double>) {
    v = f;
  } else {
    constexpr int n = T::RowsAtCompileTime;
    v.resize(f.size() / n);
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int k = 0; k < n; ++k) v[i][k] = f[i * n + static_cast<std::size_t>(k)];
  }
}
template <class W, class T>
void put_vecs(W& w, const std::vector<T>& v) { w.put(flat(v)); }
template <class R, class T>
void get_vecs(R& r, std::vector<T>& v) {
  std::vector<double> f;
  r.get(f);
  unflat(f, v);
}
}  // namespace detail

/// Kind tag of a simulation's checkpoint: "engine2d" / "engine3d" plus the number of laws.
template <class Sim>
std::string checkpoint_kind() {
  return std::string("rptdem-engine") + (Sim::dim == 2 ? "2d" : "3d") + "-laws" +
         std::to_string(Sim::model::count);
}

template <class Sim, class W>
void save(const Sim& s, W& w) {
  using namespace detail;
  const auto& P = s.P;
  put_vecs(w, P.x); put_vecs(w, P.v); put_vecs(w, P.w); put_vecs(w, P.f); put_vecs(w, P.m);
  put_vecs(w, P.acc); put_vecs(w, P.wacc); put_vecs(w, P.f_ext);
  w.put(P.r); w.put(P.mass); w.put(P.inertia); w.put(P.id); w.put(P.flags); w.put(P.damage);
  std::vector<double> wo;
  for (const auto& wl : s.walls)
    for (int k = 0; k < Sim::dim; ++k) wo.push_back(wl.origin[k]);
  w.put(wo);
  w.put(static_cast<std::uint64_t>(s.groups.size()));
  for (const auto& g : s.groups) {
    for (const auto& a : g.axis) w.put(a);
    for (int k = 0; k < Sim::dim; ++k) {
      w.put(g.velocity[k]); w.put(g.displacement[k]); w.put(g.force[k]); w.put(g.stiffness[k]);
    }
    w.put(g.contacts);
  }
  w.put(s.step_count); w.put(s.t_mech); w.put(s.t_rpt); w.put(s.dt);
  w.put(s.cracks_tension); w.put(s.cracks_shear); w.put(s.cracks); w.put(s.energy);
  w.put(s.sum_contact_force); w.put(s.active_contacts); w.put(s.rebuilds);
  w.put(s.contacts);
  Sim::model::for_each_law([&](auto I) { w.put(s.pools.template get<decltype(I)::value>()); });
  w.put(s.wcontacts); w.put(s.wstates);
  w.put(s.next_id_); w.put(s.skin_); w.put(s.extra_cutoff_);
  w.put(static_cast<std::uint8_t>(s.contacts_built_));
  w.put(static_cast<std::uint8_t>(s.need_rebuild_));
  put_vecs(w, s.x_ref_); put_vecs(w, s.wall_ref_); put_vecs(w, s.cf_); put_vecs(w, s.cm1_);
  put_vecs(w, s.cm2_); w.put(s.cev_); w.put(s.cbrk_); put_vecs(w, s.wf_); put_vecs(w, s.wm_);
  w.put(s.csr_start_); w.put(s.csr_);
  w.put(s.settings.kappa);  // dynamic once a stage adapts it (engine/kappa_adapt.hpp)
}

template <class Sim, class R>
void load(Sim& s, R& r) {
  using namespace detail;
  auto& P = s.P;
  get_vecs(r, P.x); get_vecs(r, P.v); get_vecs(r, P.w); get_vecs(r, P.f); get_vecs(r, P.m);
  get_vecs(r, P.acc); get_vecs(r, P.wacc); get_vecs(r, P.f_ext);
  r.get(P.r); r.get(P.mass); r.get(P.inertia); r.get(P.id); r.get(P.flags); r.get(P.damage);
  std::vector<double> wo;
  r.get(wo);
  if (wo.size() != s.walls.size() * Sim::dim)
    throw std::runtime_error("engine checkpoint: wall count differs from the configured walls");
  for (std::size_t i = 0; i < s.walls.size(); ++i)
    for (int k = 0; k < Sim::dim; ++k) s.walls[i].origin[k] = wo[i * Sim::dim + static_cast<std::size_t>(k)];
  const auto ng = r.template get<std::uint64_t>();
  if (ng != s.groups.size())
    throw std::runtime_error("engine checkpoint: wall group count differs from the configuration");
  for (auto& g : s.groups) {
    for (auto& a : g.axis) r.get(a);
    for (int k = 0; k < Sim::dim; ++k) {
      r.get(g.velocity[k]); r.get(g.displacement[k]); r.get(g.force[k]); r.get(g.stiffness[k]);
    }
    r.get(g.contacts);
  }
  r.get(s.step_count); r.get(s.t_mech); r.get(s.t_rpt); r.get(s.dt);
  r.get(s.cracks_tension); r.get(s.cracks_shear); r.get(s.cracks); r.get(s.energy);
  r.get(s.sum_contact_force); r.get(s.active_contacts); r.get(s.rebuilds);
  r.get(s.contacts);
  Sim::model::for_each_law([&](auto I) { r.get(s.pools.template get<decltype(I)::value>()); });
  r.get(s.wcontacts); r.get(s.wstates);
  r.get(s.next_id_); r.get(s.skin_); r.get(s.extra_cutoff_);
  s.contacts_built_ = r.template get<std::uint8_t>() != 0;
  s.need_rebuild_ = r.template get<std::uint8_t>() != 0;
  get_vecs(r, s.x_ref_); get_vecs(r, s.wall_ref_); get_vecs(r, s.cf_); get_vecs(r, s.cm1_);
  get_vecs(r, s.cm2_); r.get(s.cev_); r.get(s.cbrk_); get_vecs(r, s.wf_); get_vecs(r, s.wm_);
  r.get(s.csr_start_); r.get(s.csr_);
  if (r.version() >= 2) {
    const double kappa = r.template get<double>();
    if (kappa != s.settings.kappa) {
      s.settings.kappa = kappa;
      s.prepare();  // pushes the restored kappa into the laws' RPT params
    }
  }
}

template <class Sim, class W>
void save(const protocol<Sim>& p, W& w) {
  w.put(p.index); w.put(p.stage_step); w.put(p.stage_t0); w.put(p.ramp_from);
  w.put(static_cast<std::uint8_t>(p.started)); w.put(static_cast<std::uint8_t>(p.static_reached));
  w.put(p.kappa_now); w.put(p.adapt_sum); w.put(p.adapt_n); w.put(p.adapt_changes);
}
template <class Sim, class R>
void load(protocol<Sim>& p, R& r) {
  r.get(p.index); r.get(p.stage_step); r.get(p.stage_t0); r.get(p.ramp_from);
  p.started = r.template get<std::uint8_t>() != 0;
  p.static_reached = r.template get<std::uint8_t>() != 0;
  if (r.version() >= 2) {  // version 1 had no adaptive kappa: it stays off
    r.get(p.kappa_now); r.get(p.adapt_sum); r.get(p.adapt_n); r.get(p.adapt_changes);
  }
}

}  // namespace rptdem::engine
