// rptdem/core/host_contract.hpp: what any host (an engine, a LAMMPS pair style) needs from
// any contact law beyond evaluate(), so that it never looks inside a law. Each law
// specialises host_traits<Law> in its own header; HostLaw<Law> checks the whole contract.
//   stiffness(p, k)   stiffness for the critical time step (theory §5.3)
//   keep_alive(r)     keep the contact beyond the neighbour list after this result (§3.10)
//   outlives_neighbours  some results of this law keep_alive (a contact installed with it
//                     starts kept)
//   breaks(r)         bonds broken by this evaluation, by mode
//   bonds(s)          bonds of a state now and at installation (damage field)
//   skips_when_open, open_gap(p)  an open contact with no history beyond this gap gives
//                     zero force and an unchanged state: the host may skip it
//   doubles, pack, unpack, swap   raw storage of the state (N doubles per neighbour) and the
//                     state of the same contact with pieces 1 and 2 exchanged
//   friction(p), with_friction(p, mu), with_friction(s, mu)   the law's Coulomb coefficient,
//                     and params or a state with another one (a host packing a sample
//                     frictionless, theory §5.6 step 1, then restoring the grains' friction)
// A law whose contacts a host can install as bonds (theory §3.9, §4) is a BondingLaw too:
//   bond_defaults(p)  the bond initial(p, k) makes: bonded, the params' mean strengths
//   bond(p, k, b)     the state of a bond installed now with the host's values b
#pragma once

#include "rptdem/core/concepts.hpp"
#include "rptdem/core/energy.hpp"
#include "rptdem/core/events.hpp"
#include "rptdem/core/kinematics.hpp"
#include "rptdem/core/vec.hpp"

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace rptdem {

/// Stiffness of one contact for the host's critical time step (theory §5.3).
struct step_stiffness {
  double kn = 0.0;    ///< translational normal stiffness [N/m]
  double ks = 0.0;    ///< translational shear stiffness [N/m]
  double krot = 0.0;  ///< rotational stiffness of the contact itself [N m/rad]
};

/// Bonds (bonded elements) broken by one evaluation, by mode.
struct bond_breaks {
  std::uint8_t tension = 0;  ///< broken in tension [-]
  std::uint8_t shear = 0;    ///< broken in shear [-]
};

/// Bonds (bonded elements) of one contact state.
struct bond_counts {
  int now = 0;        ///< bonded now [-]
  int installed = 0;  ///< bonded at installation [-]
};

/// How an installed bond starts (theory §3.9).
enum class bond_kind : std::uint8_t {
  bonded = 0,  ///< bonded, carrying what it is installed with
  slit = 1,    ///< unbonded and touching: frictional, no tension
  gapped = 2,  ///< unbonded and open by the law's initial gap
};

/// The values a host installs one bond with: its kind, its strengths (the law's means from
/// bond_defaults, or the host's draws around them) and the force it already carries.
template <int Dim>
struct bond_install {
  bond_kind kind = bond_kind::bonded;
  double tensile_strength = 0.0;  ///< [Pa]
  double cohesion = 0.0;          ///< [Pa]
  /// Force on piece 2 carried from installation on, e.g. that of the contact the bond
  /// replaces, so an assembly at rest stays at rest; zero: stress-free [N].
  vec<Dim> force = vec<Dim>::Zero();
};

/// The host contract of a law; specialised next to each law.
template <class Law>
struct host_traits;

/// The result fields every law shares (what a host sums whatever the law).
template <class L>
concept SharedResult = requires(const typename L::result& r) {
  { r.force } -> std::convertible_to<vec<L::dim>>;
  { r.moment1 } -> std::convertible_to<angular<L::dim>>;
  { r.moment2 } -> std::convertible_to<angular<L::dim>>;
  { r.energy } -> std::convertible_to<contact_energy>;
  { r.events } -> std::convertible_to<contact_event>;
  { r.next } -> std::convertible_to<typename L::state>;
};

/// A law any host can drive through host_traits alone.
template <class L>
concept HostLaw =
    ContactLaw<L> && SharedResult<L> && std::default_initializable<typename L::state> &&
    requires(const typename L::params& p, const typename L::state& s,
             const typename L::result& r, const contact_kinematics<L::dim>& k, double* out,
             const double* in) {
      { host_traits<L>::stiffness(p, k) } -> std::same_as<step_stiffness>;
      { host_traits<L>::keep_alive(r) } -> std::same_as<bool>;
      { std::bool_constant<host_traits<L>::outlives_neighbours>{} };
      { host_traits<L>::breaks(r) } -> std::same_as<bond_breaks>;
      { host_traits<L>::bonds(s) } -> std::same_as<bond_counts>;
      { std::bool_constant<host_traits<L>::skips_when_open>{} };
      { host_traits<L>::open_gap(p) } -> std::same_as<double>;
      { std::integral_constant<int, host_traits<L>::doubles>{} };
      host_traits<L>::pack(s, out);
      { host_traits<L>::unpack(in) } -> std::same_as<typename L::state>;
      { host_traits<L>::swap(s) } -> std::same_as<typename L::state>;
      { host_traits<L>::friction(p) } -> std::same_as<double>;
      { host_traits<L>::with_friction(p, 0.0) } -> std::same_as<typename L::params>;
      { host_traits<L>::with_friction(s, 0.0) } -> std::same_as<typename L::state>;
    };

/// A law whose contacts a host can install as bonds (theory §3.9, §4).
template <class L>
concept BondingLaw =
    HostLaw<L> && requires(const typename L::params& p, const contact_kinematics<L::dim>& k,
                           const bond_install<L::dim>& b) {
      { host_traits<L>::bond_defaults(p) } -> std::same_as<bond_install<L::dim>>;
      { host_traits<L>::bond(p, k, b) } -> std::same_as<typename L::state>;
    };

/// Raw storage generated from one field list: a state lists its fields once, as
/// `template <class S, class V> static void fields(S& s, V& v)` calling v(x) for a double,
/// a bool or a std::array of doubles, and v.coded(x, encode, decode) for a field stored as
/// one double through a codec. pack, unpack and the number of doubles then follow.
namespace raw {
struct counter {
  int n = 0;
  constexpr void operator()(const double&) { ++n; }
  constexpr void operator()(const bool&) { ++n; }
  template <std::size_t N>
  constexpr void operator()(const std::array<double, N>&) { n += static_cast<int>(N); }
  template <class T, class E, class D>
  constexpr void coded(const T&, E&&, D&&) { ++n; }
};
struct writer {
  double* out;
  int i = 0;
  void operator()(const double& x) { out[i++] = x; }
  void operator()(const bool& b) { out[i++] = b ? 1.0 : 0.0; }
  template <std::size_t N>
  void operator()(const std::array<double, N>& a) {
    for (double x : a) out[i++] = x;
  }
  template <class T, class E, class D>
  void coded(const T& x, E&& encode, D&&) { out[i++] = encode(x); }
};
struct reader {
  const double* in;
  int i = 0;
  void operator()(double& x) { x = in[i++]; }
  void operator()(bool& b) { b = in[i++] != 0.0; }
  template <std::size_t N>
  void operator()(std::array<double, N>& a) {
    for (double& x : a) x = in[i++];
  }
  template <class T, class E, class D>
  void coded(T& x, E&&, D&& decode) { decode(x, in[i++]); }
};

/// Number of doubles the field list F::fields stores for a State.
template <class F, class State>
constexpr int doubles() {
  State s{};
  counter c;
  F::fields(s, c);
  return c.n;
}
template <class F, class State>
void pack(const State& s, double* out) {
  writer w{out};
  F::fields(s, w);
}
template <class F, class State>
State unpack(const double* in) {
  State s{};
  reader r{in};
  F::fields(s, r);
  return s;
}
}  // namespace raw

}  // namespace rptdem
