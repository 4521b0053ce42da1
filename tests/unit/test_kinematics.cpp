// Contact kinematics builders and the shear-frame rotation (theory §2.1, 2.4).
#include <doctest/doctest.h>

#include "rptdem/core/kinematics_builders.hpp"
#include "rptdem/core/shear_frame.hpp"

#include <cmath>
#include <random>

using namespace rptdem;

TEST_CASE("ball-ball kinematics: normal, gap, contact point, relative velocity with spin") {
  ball<2> b1{.position = {0.0, 0.0}, .velocity = {1.0, 0.0}, .spin = 2.0, .radius = 1.0, .mass = 2.0};
  ball<2> b2{.position = {1.9, 0.0}, .velocity = {0.0, 0.5}, .spin = -1.0, .radius = 1.0, .mass = 6.0};
  const auto k = ball_ball<2>(b1, b2, 1e-3, 5.0);
  CHECK(k.normal.x() == doctest::Approx(1.0));
  CHECK(k.gap == doctest::Approx(-0.1));
  CHECK(k.point.x() == doctest::Approx(0.95));  // mid-overlap
  CHECK(k.branch1.x() == doctest::Approx(0.95));
  CHECK(k.branch2.x() == doctest::Approx(-0.95));
  // v_c = [v2 + w2 x r2] - [v1 + w1 x r1]; w x r = w (-r_y, r_x)
  CHECK(k.velocity.x() == doctest::Approx(-1.0));
  CHECK(k.velocity.y() == doctest::Approx(0.5 + (-1.0) * (-0.95) - 2.0 * 0.95));
  CHECK(k.radius == 1.0);
  CHECK(k.length == 2.0);
  CHECK(k.mass == doctest::Approx(1.5));
  CHECK(k.time == 5.0);
  // Coincident centres: a finite normal, never NaN.
  b2.position = b1.position;
  CHECK(ball_ball<2>(b1, b2, 1e-3).normal.allFinite());
}

TEST_CASE("ball-wall kinematics: plane and segment closest points") {
  ball<3> b{.position = {0.3, 0.2, 0.9}, .velocity = {0.0, 0.0, -1.0}, .spin = {0, 0, 0}, .radius = 1.0, .mass = 3.0};
  wall_point<3> w;
  w.closest = closest_on_plane<3>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), b.position);
  w.velocity = Eigen::Vector3d(0.0, 0.0, 0.5);
  const auto k = ball_wall<3>(b, w, 1e-3);
  CHECK((k.normal - Eigen::Vector3d(0, 0, -1)).norm() < 1e-15);  // ball centre -> wall
  CHECK(k.gap == doctest::Approx(-0.1));
  CHECK(k.velocity.z() == doctest::Approx(1.5));  // wall rises, ball falls: closing... of piece 2 rel. 1
  CHECK(k.velocity.dot(k.normal) == doctest::Approx(-1.5));  // closing rate
  CHECK(k.mass == 3.0);
  CHECK(k.length == 1.0);
  // Segment: beyond its end the closest point is the end point.
  const vec<2> a(0.0, 0.0), e(1.0, 0.0);
  CHECK((closest_on_segment<2>(a, e, vec<2>(2.0, 1.0)) - e).norm() == 0.0);
  CHECK((closest_on_segment<2>(a, e, vec<2>(0.4, 1.0)) - vec<2>(0.4, 0.0)).norm() < 1e-15);
}

TEST_CASE("tilt maps n_old to n_new and preserves lengths; twirl rotates about n") {
  std::mt19937_64 gen(11);
  std::normal_distribution<double> g;
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d n0(g(gen), g(gen), g(gen)), n1(g(gen), g(gen), g(gen)), v(g(gen), g(gen), g(gen));
    n0.normalize();
    n1.normalize();
    CHECK((tilt(n0, n0, n1) - n1).norm() < 1e-14);
    CHECK(tilt(v, n0, n1).norm() == doctest::Approx(v.norm()).epsilon(1e-14));
    const Eigen::Vector3d vp = v - v.dot(n0) * n0;  // in the old plane -> in the new plane
    CHECK(std::fabs(tilt(vp, n0, n1).dot(n1)) < 1e-14 * vp.norm());
    const Eigen::Vector3d t = twirl(vp, n0, 0.5 * M_PI);
    CHECK(t.dot(vp) == doctest::Approx(0.0).scale(vp.squaredNorm()));
    CHECK((t - n0.cross(vp)).norm() < 1e-14 * vp.norm());
  }
  // A reversed normal keeps in-plane vectors.
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), s = Eigen::Vector3d::UnitX();
  CHECK((tilt(s, n, -n) - s).norm() == 0.0);
}

TEST_CASE("twirl: the small-angle series equals sin/cos to round-off") {
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;
  const Eigen::Vector3d v = Eigen::Vector3d(2.0, -1.0, 0.0);  // in the plane of n
  for (double theta : {1e-9, 1e-6, 3e-4, 9.99e-4, -7e-4, 1.001e-3}) {
    const Eigen::Vector3d ref = v * std::cos(theta) + n.cross(v) * std::sin(theta);
    CHECK((twirl(v, n, theta) - ref).norm() <= 4e-16 * v.norm());
  }
}
