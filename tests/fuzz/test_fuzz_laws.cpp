// Fuzz test of every law: random parameters that validate() accepts, random kinematics
// that check_kinematics() accepts, contacts stepped from their own states. Each step must
// give finite forces, moments, energies and state (rptdem/core/bounds.hpp), no tension in
// a frictional unit (LM spring, unbonded flat-joint element) and the Coulomb bound
// |F_s| <= mu F_n (+ A_e c_r for a residual element) with the mu of the step.
// RPTDEM_FUZZ_SCALE multiplies the contacts (scripts/fuzz_laws.sh runs a long one),
// RPTDEM_FUZZ_SEED replays another sequence; a failure names law, seed, contact and step.
#include <doctest/doctest.h>

#include "fuzz_support.hpp"

#include "rptdem/core/host_contract.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>

using namespace rptdem;
using namespace rptdem::fuzz;

namespace {

constexpr double round_off = 1e-12;
/// Forces below this are at round-off in absolute terms: the kernels take |F_s| as
/// sqrt(F_1^2 + F_2^2), whose squares underflow there (theory's forces are far above) [N].
constexpr double force_floor = 1e-150;

template <class R>
bool finite_result(const R& r) {
  bool ok = r.force.allFinite() && std::isfinite(r.energy.strain) &&
            std::isfinite(r.energy.slip) && std::isfinite(r.energy.creep) &&
            std::isfinite(r.energy.dashpot);
  if constexpr (std::is_same_v<decltype(r.moment1), double>) {
    ok = ok && std::isfinite(r.moment1) && std::isfinite(r.moment2);
  } else {
    ok = ok && r.moment1.allFinite() && r.moment2.allFinite();
  }
  return ok;
}

template <class Law>
bool finite_state(const typename Law::state& s) {
  using traits = host_traits<Law>;
  std::array<double, traits::doubles> raw{};
  traits::pack(s, raw.data());
  for (double v : raw)
    if (!std::isfinite(v)) return false;
  return true;
}

double magnitude(double fs) { return std::fabs(fs); }
double magnitude(const packed<2>& fs) { return std::hypot(fs[0], fs[1]); }
double magnitude(const packed<3>& fs) { return std::hypot(fs[0], fs[1], fs[2]); }

/// "" when the step's frictional units obey no tension and the Coulomb bound, else why.
template <int Dim, class K>
std::string unit_bounds(const linear_model<Dim, K>&, const typename linear_model<Dim, K>::params&,
                        const linear_state<Dim>& before, const linear_state<Dim>& after) {
  std::ostringstream why;
  if (!(after.fn >= 0.0)) why << "LM spring in tension: F_n = " << after.fn;
  const double fs = magnitude(after.fs), cap = before.mu_c * after.fn;
  if (!(fs <= cap * (1.0 + round_off) + force_floor))
    why << "LM |F_s| = " << fs << " > mu F_n = " << cap << " (mu " << before.mu_c << ")";
  return why.str();
}

template <int Dim, int Nr, int Na, class K>
std::string unit_bounds(const flat_joint_model<Dim, Nr, Na, K>&,
                        const typename flat_joint_model<Dim, Nr, Na, K>::params& p,
                        const typename flat_joint_model<Dim, Nr, Na, K>::state& before,
                        const typename flat_joint_model<Dim, Nr, Na, K>::state& after) {
  using law = flat_joint_model<Dim, Nr, Na, K>;
  const auto& layout = law::geometry::get();
  std::ostringstream why;
  for (std::size_t e = 0; e < static_cast<std::size_t>(law::elements); ++e) {
    const auto& el = after.elem[e];
    if (el.bonded) continue;
    const double area = layout.e[e].area * after.radius * (Dim == 2 ? 1.0 : after.radius);
    const double fs = magnitude(el.fs);
    const double cap = before.elem[e].mu_c * el.fn + (el.residual ? area * p.coh_res : 0.0);
    if (!(el.fn >= 0.0)) why << "element " << e << " in tension: F_n = " << el.fn << "; ";
    if (!(fs <= cap * (1.0 + round_off) + force_floor))
      why << "element " << e << " |F_s| = " << fs << " > mu F_n (+ A_e c_r) = " << cap << "; ";
  }
  return why.str();
}

template <int Dim, class K>
linear_state<Dim> start(const linear_model<Dim, K>&, const typename linear_model<Dim, K>::params& p,
                        const contact_kinematics<Dim>& k, source&) {
  return linear_model<Dim, K>::initial(p, k);
}

template <int Dim, int Nr, int Na, class K>
typename flat_joint_model<Dim, Nr, Na, K>::state start(
    const flat_joint_model<Dim, Nr, Na, K>&,
    const typename flat_joint_model<Dim, Nr, Na, K>::params& p, const contact_kinematics<Dim>& k,
    source& r) {
  using law = flat_joint_model<Dim, Nr, Na, K>;
  auto in = default_install<Dim>(p, static_cast<fj_interface>(r.integer(0, fj_interface_count - 1)));
  if (r.chance(0.5)) {
    const double kn = law::stiffness(p, k).kn;  // k_n A [N/m]
    // A force of up to the one a tenth of the radius of overlap gives, or the bound.
    const double f = std::min(bounds::force_max, kn * 0.1 * law::radius_of(p, k) * r.uniform(0.0, 1.0));
    in.init_force = r.direction<Dim>() * (r.chance(0.05) ? bounds::force_max : f);
  }
  in.validate();
  return law::initial(p, k, in);
}

/// `contacts` contacts of `steps` steps each; returns the number of failing contacts and
/// puts the first failure's description in `first`.
template <class Law>
int fuzz_law(const char* name, std::uint64_t seed, int contacts, int steps, std::string& first) {
  source r(seed);
  int failures = 0;
  for (int c = 0; c < contacts; ++c) {
    const auto p = random_params(r, static_cast<const Law*>(nullptr));
    REQUIRE_NOTHROW(p.validate());
    motion<Law::dim> m(r);
    auto k = m.step(r, 0.0);
    REQUIRE_NOTHROW(check_kinematics(k));
    auto s = start(Law{}, p, k, r);
    for (int i = 0; i < steps; ++i) {
      k = m.step(r, i * m.dt);
      check_kinematics(k);
      const auto res = Law::evaluate(p, s, k);
      std::string why;
      if (!finite_result(res)) why = "non-finite result; ";
      if (!finite_state<Law>(res.next)) why += "non-finite state; ";
      why += unit_bounds(Law{}, p, s, res.next);
      if (!why.empty()) {
        if (failures++ == 0) {
          std::ostringstream os;
          os << name << ": seed " << seed << ", contact " << c << ", step " << i << ": " << why
             << " (radius " << k.radius << " m, dt " << k.dt << " s, gap " << k.gap << " m)";
          first = os.str();
        }
        break;
      }
      s = res.next;
    }
  }
  return failures;
}

template <class Law>
void run(const char* name, int contacts, int steps = 40) {
  std::string first;
  const int n = contacts * scale();
  const int failures = fuzz_law<Law>(name, seed(), n, steps, first);
  INFO(first);
  CHECK_MESSAGE(failures == 0, failures << " of " << n << " contacts failed");
}

}  // namespace

// Contacts per law at scale 1 (40 steps each): about a second in all, a few under the
// sanitizers.
TEST_CASE("fuzz: the linear model, 2D and 3D, both rate laws and without RPT") {
  run<linear_model<2>>("linear_model<2>", 2000);
  run<linear_model<3>>("linear_model<3>", 2000);
  run<linear_model<3, rpt<exp_law>>>("linear_model<3, exp_law>", 1000);
  run<linear_model<2, no_rpt>>("linear_model<2, no_rpt>", 500);
}

TEST_CASE("fuzz: the flat joint, 2D") {
  run<flat_joint_model<2, 1>>("flat_joint_model<2, 1>", 1000);
  run<flat_joint_model<2, 2>>("flat_joint_model<2, 2>", 1500);
  run<flat_joint_model<2, 3, 1, rpt<exp_law>>>("flat_joint_model<2, 3, exp_law>", 1000);
}

TEST_CASE("fuzz: the flat joint, 3D layouts") {
  run<flat_joint_model<3, 1, 1>>("flat_joint_model<3, 1, 1>", 750);
  run<flat_joint_model<3, 1, 3>>("flat_joint_model<3, 1, 3>", 1000);
  run<flat_joint_model<3, 2, 4>>("flat_joint_model<3, 2, 4>", 1000);
  run<flat_joint_model<3, 2, 4, no_rpt>>("flat_joint_model<3, 2, 4, no_rpt>", 500);
  run<flat_joint_model<3, 3, 6, rpt<exp_law>>>("flat_joint_model<3, 3, 6, exp_law>", 500);
}
