// Flat joint, 3D: the Coulomb bound |F_s| <= mu F_n (+ A_e c_r) and no tension hold in every
// unbonded element, also when an element breaks in shear while partly open and the
// quadrature that gives its normal force is coarse (theory §3.4, 3.6, 3.7).
#include <doctest/doctest.h>

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/flat_joint_quadrature.hpp"
#include "test_flat_joint_support.hpp"

#include <cmath>

using namespace rptdem;

namespace {

using fj3_24 = flat_joint_model<3, 2, 4, no_rpt>;

/// A bonded 2 x 4 interface compressed, bent about z (gap slope along y) and sheared along
/// y in one step, hard enough that some elements break in shear while partly open.
fj3_24::result break_partly_open(int quad_points, double coh_res) {
  auto p = fjt::params<fj3_24>();
  p.res_mode = fj_residual::residual;
  p.coh_res = coh_res;
  p.quad_points = quad_points;
  p.validate();
  auto k = fjt::kin<3>(1e-3, 1e-6);
  const auto s = fj3_24::initial(p, k);
  k.gap = -1.2205248798637563e-06;
  k.spin2 = Eigen::Vector3d(0.0, 0.0, 1220.5297621164927);
  k.velocity = Eigen::Vector3d(0.0, 15.390411759459067, 0.0);
  return fj3_24::evaluate(p, s, k);
}

double element_area(int e, double radius) {
  return fj3_24::geometry::get().e[static_cast<std::size_t>(e)].area * radius * radius;
}

}  // namespace

TEST_CASE("3D: an element broken in shear while partly open keeps |F_s| <= mu F_n + A_e c_r") {
  for (int nq : {1, 2, 3, 8, 0}) {
    for (double coh_res : {0.0, 2e6}) {
      CAPTURE(nq);
      CAPTURE(coh_res);
      const auto r = break_partly_open(nq, coh_res);
      REQUIRE(r.break_count > 0);
      int partly_open_shear = 0;
      for (int b = 0; b < r.break_count; ++b) {
        const auto& br = r.breaks[static_cast<std::size_t>(b)];
        if (br.mode != break_mode::shear) continue;
        const auto& el = r.next.elem[static_cast<std::size_t>(br.element)];
        CHECK(el.fn >= 0.0);
        const double fs = std::hypot(el.fs[0], el.fs[1]);
        const double limit =
            fjt::params<fj3_24>().mu * el.fn +
            (el.residual ? coh_res * element_area(br.element, r.next.radius) : 0.0);
        CHECK(fs <= limit * (1.0 + 1e-13));
        if (el.fn > 0.0 && fs > 0.0) ++partly_open_shear;
      }
      CHECK(partly_open_shear > 0);  // the case is the one that broke the bound
    }
  }
}

TEST_CASE("3D partly open quadrature never gives a negative (tensile) normal force") {
  // Openings whose compressed part is a sliver: the sums of the split quadrature cancel to
  // round-off there; before, they came out slightly below zero.
  struct sliver {
    int element;
    double gs, ws, wt;
    int nq;
  };
  const auto& l24 = fj::layout<3, 2, 4>::get();
  const auto& l36 = fj::layout<3, 3, 6>::get();
  const sliver cases24[] = {
      {7, -4.5030029579150471e-07, 0.00090059744938553285, -0.00092377186618215258, 0},
      {0, 3.8002649367782195e-07, -0.0007600530586888305, 0.00087824172616195238, 0},
      {0, 6.420829224302353e-07, -0.00099755016884357913, -0.00080868796292346795, 0}};
  for (const auto& c : cases24) {
    const auto r = fj::unbonded_sector(l24.e[static_cast<std::size_t>(c.element)], 1e-3, c.gs,
                                       c.ws, c.wt, 1e13, c.nq);
    CHECK(r.fn >= 0.0);
    CHECK(r.energy >= 0.0);
  }
  const auto r = fj::unbonded_sector(l36.e[7], 1e-3, 7.0124822003876971e-07,
                                     0.00054271907342915468, -0.00090125891560353748, 1e13, 8);
  CHECK(r.fn >= 0.0);
  CHECK(r.energy >= 0.0);
}
