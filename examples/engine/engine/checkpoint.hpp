// engine/checkpoint.hpp: the complete dynamic state of a simulation (and of its protocol
// position) into a checkpoint archive and back, so a restarted run continues bit for bit.
// The archive is any writer/reader with put(T)/put(vector<T>)/get(...) of padding-free data
// (io/checkpoint.hpp: versioned, checksummed, atomic). Records with padding are written field
// by field and law states as their host-contract doubles (rptdem/core/host_contract.hpp), so
// that equal states give byte-identical files. Settings, law params and the stage list are
// not stored: the host rebuilds them from its config (the driver stores the resolved config
// in the checkpoint too), then calls load().
#pragma once

#include "engine/protocol.hpp"
#include "engine/simulation.hpp"

#include "rptdem/core/host_contract.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace rptdem::engine {

// 2: adaptive kappa state; 3: kappa, owned by the simulation, stored with its clocks;
// 4: the kappa controller's whole memory (settled start, rate anchors, collapse);
// 5: records field by field and law states as doubles, no padding bytes (1-4 stored records
// as their bytes, padding included; load() still reads 2-4).
inline constexpr std::uint32_t checkpoint_version = 5;
/// The first version that stores no record as its bytes.
inline constexpr std::uint32_t checkpoint_field_version = 5;
/// Oldest version load() accepts: version 1 did not store kappa, so a run restarted from it
/// could not know the RPT time scale it was at.
inline constexpr std::uint32_t checkpoint_min_version = 2;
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
// The two directions of one field list (simulation::fields: its pieces' own lists in archive
// order): an archive adapter applies `a(x)` to plain padding-free fields, `a.vecs(v)` to
// vectors of Eigen vectors (stored flat), `a.flag(b)` to bools (one byte), `a.record(x)` and
// `a.records(v)` to records with a field list (T::fields(x, a)), `a.template states<Law>(v)`
// to a vector of law states (the law's doubles, host contract pack/unpack), `a.count(n,
// what)` to a size the configuration fixes (written; read back and checked) and `a.kappa(c)`
// to the RPT time scale of the run's clock (written with the clocks since version 3). One
// list, so the writer and the reader cannot get out of step.
template <class W>
struct saver {
  W& w;
  template <class T>
  void operator()(const T& x) { w.put(x); }
  template <class T>
  void vecs(const std::vector<T>& v) { w.put(flat(v)); }
  void flag(bool b) { w.put(static_cast<std::uint8_t>(b ? 1 : 0)); }
  template <class T>
  void record(const T& x) { T::fields(x, *this); }
  template <class T>
  void records(const std::vector<T>& v) {
    w.put(static_cast<std::uint64_t>(v.size()));
    for (const auto& x : v) T::fields(x, *this);
  }
  template <class Law>
  void states(const std::vector<typename Law::state>& v) {
    w.put(static_cast<std::uint64_t>(v.size()));
    std::array<double, host_traits<Law>::doubles> d{};
    for (const auto& x : v) {
      host_traits<Law>::pack(x, d.data());
      w.put(d);
    }
  }
  void count(std::size_t n, const char*) { w.put(static_cast<std::uint64_t>(n)); }
  template <class S>
  void kappa(const S& s) { w.put(s.kappa()); }
};
template <class R>
struct loader {
  R& r;
  bool raw() const { return r.version() < checkpoint_field_version; }
  template <class T>
  void operator()(T& x) { r.get(x); }
  template <class T>
  void vecs(std::vector<T>& v) {
    std::vector<double> f;
    r.get(f);
    unflat(f, v);
  }
  void flag(bool& b) { b = r.template get<std::uint8_t>() != 0; }
  template <class T>
  void record(T& x) {
    if (raw()) r.get_raw(x);
    else T::fields(x, *this);
  }
  template <class T>
  void records(std::vector<T>& v) {
    if (raw()) return r.get_raw(v);
    v.resize(static_cast<std::size_t>(r.count(1)));
    for (auto& x : v) T::fields(x, *this);
  }
  template <class Law>
  void states(std::vector<typename Law::state>& v) {
    if (raw()) return r.get_raw(v);
    std::array<double, host_traits<Law>::doubles> d{};
    v.resize(static_cast<std::size_t>(r.count(sizeof d)));
    for (auto& x : v) {
      r.get(d);
      x = host_traits<Law>::unpack(d.data());
    }
  }
  void count(std::size_t n, const char* what) {
    if (r.template get<std::uint64_t>() != n)
      throw std::runtime_error(std::string("engine checkpoint: ") + what +
                               " count differs from the configuration");
  }
  template <class S>
  void kappa(S& s) {
    if (r.version() >= 3) s.set_kappa(r.template get<double>());  // 2: after the record
  }
};

// The simulation's dynamic state in archive order (S is Sim or const Sim).
template <class S, class A>
void state_fields(S& s, A& a) {
  std::remove_const_t<S>::fields(s, a);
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
  detail::saver<W> a{w};
  detail::state_fields(s, a);
}

/// Restores s (kappa included) from r. Throws std::runtime_error for a version-1 archive,
/// which did not store kappa.
template <class Sim, class R>
void load(Sim& s, R& r) {
  if (r.version() < checkpoint_min_version)
    throw std::runtime_error("engine checkpoint: version " + std::to_string(r.version()) +
                             " does not store the RPT time scale kappa; cannot restart from it "
                             "(versions " + std::to_string(checkpoint_min_version) + " to " +
                             std::to_string(checkpoint_version) + " can)");
  detail::loader<R> a{r};
  detail::state_fields(s, a);
  if (r.version() == 2) s.set_kappa(r.template get<double>());  // stored after the record
}

/// The controller's memory in archive order, for both directions (M is kappa_memory or
/// const kappa_memory; `a(x)` one field).
template <class M, class A>
void memory_fields(M& m, A&& a) {
  a(m.kappa); a(m.sum); a(m.n); a(m.changes);
  a(m.settled); a(m.t_settled); a(m.e_settled);
  a(m.t_a); a(m.e_a); a(m.t_b); a(m.e_b); a(m.time_scale); a(m.rise_time);
  a(m.over); a(m.over_t); a(m.over_e); a(m.collapse_t); a(m.collapse_e);
  a(m.last_t); a(m.last_e);
}

template <class Sim, class W>
void save(const protocol<Sim>& p, W& w) {
  w.put(p.index); w.put(p.stage_step); w.put(p.stage_t0); w.put(p.ramp_from);
  w.put(static_cast<std::uint8_t>(p.started)); w.put(static_cast<std::uint8_t>(p.static_reached));
  memory_fields(p.control, [&w](const auto& x) { w.put(x); });
}
template <class Sim, class R>
void load(protocol<Sim>& p, R& r) {
  r.get(p.index); r.get(p.stage_step); r.get(p.stage_t0); r.get(p.ramp_from);
  p.started = r.template get<std::uint8_t>() != 0;
  p.static_reached = r.template get<std::uint8_t>() != 0;
  p.control = kappa_memory{};
  auto& m = p.control;
  if (r.version() >= 4) {
    memory_fields(m, [&r](auto& x) { r.get(x); });
  } else if (r.version() >= 2) {
    // Versions 2-3 kept the rule's state only: a stage resumed from them finds its settled
    // start again at its next quasi-static window.
    r.get(m.kappa); r.get(m.sum); r.get(m.n); r.get(m.changes);
  }
}

}  // namespace rptdem::engine
