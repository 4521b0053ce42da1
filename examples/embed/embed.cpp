// The shortest host loop around an rptdem law: a disc pressed onto a wall by a constant
// normal load N and pulled by a constant tangential load T = m N. The Linear Model with RPT
// (slate set) makes it creep (the disc is held from rolling, like a sliding block) at the Eyring rate s_dot = alpha sinh(beta m), measured here
// against that formula. The host owns the state; the law only computes.
#include <rptdem/rptdem.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using law = rptdem::linear_model<2>;           // 2D, RPT sinh kinetics by default
  law::params p;
  p.kn = 4e10;                                    // [N/m]
  p.ks = 2e10;                                    // [N/m]
  p.mu = 0.6;                                     // [-] Coulomb bound
  p.rpt = rptdem::presets::slate();               // Table 1 slate set
  p.validate();                                   // throws rptdem::parameter_error

  const double N = 3.3e4, m = 0.5, T = m * N;     // [N] applied loads, m = T/N
  rptdem::ball<2> disc{.position = {0.0, 1e-3 - N / p.kn}, .velocity = {0.0, 0.0},
                       .spin = 0.0, .radius = 1e-3, .mass = 1e-2};
  const rptdem::wall_point<2> floor{};           // the wall y = 0 at rest
  const double dt = 2e-7, damping = 0.7;          // [s], PFC local damping
  const double kappa = 1e3;                       // host RPT clock: 1 DEM s = 1e3 s RPT

  auto closest = [&] { return rptdem::wall_point<2>{{disc.position.x(), 0.0}, floor.velocity, 0.0}; };
  law::state s = law::initial(p, rptdem::ball_wall(disc, closest(), dt));
  const int steps = 200000;
  for (int i = 0; i < steps; ++i) {
    auto k = rptdem::ball_wall(disc, closest(), dt, i * dt);
    k.kappa = kappa;                                // dt_RPT = kappa dt for this step
    const law::result r = law::evaluate(p, s, k);  // pure: force, moments, next state
    s = r.next;                                     // the host commits
    // Piece 1 is the disc: it receives -force and moment1.
    rptdem::vec<2> f = -r.force + rptdem::vec<2>(T, -N);
    for (int d = 0; d < 2; ++d) f[d] -= damping * std::fabs(f[d]) * std::copysign(1.0, disc.velocity[d]);
    disc.velocity += dt * f / disc.mass;            // symplectic Euler; the disc slides
    disc.position += dt * disc.velocity;
  }
  const double t_rpt = steps * dt * kappa;
  const double expected = p.rpt.alpha * std::sinh(p.rpt.beta * m) * t_rpt;
  std::printf("creep slip after %.3g s of RPT time: %.6g m (Eyring: %.6g m)\n", t_rpt,
              s.creep_slip, expected);
  const bool ok = std::fabs(s.creep_slip / expected - 1.0) < 0.05;
  std::printf("%s\n", ok ? "embed: OK" : "embed: MISMATCH");
  return ok ? 0 : 1;
}
