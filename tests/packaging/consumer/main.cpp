// Compiles and runs against rptdem as a downstream project would.
#include <rptdem/rptdem.hpp>
#ifdef CONSUMER_HAS_UNITS
#include <rptdem/units/units.hpp>
#endif

#include <cmath>
#include <cstdio>

int main() {
  using law = rptdem::linear_model<3>;
  law::params p;
  p.kn = 4e10;
  p.ks = 2e10;
  p.mu = 0.6;
  p.rpt = rptdem::presets::slate();
  p.validate();
  rptdem::contact_kinematics<3> k;
  k.gap = -1e-6;
  k.dt = 1e-7;
  const auto r = law::evaluate(p, law::initial(p, k), k);
  const bool ok = std::fabs(r.force.x() - 4e4) < 1e-6 &&
                  std::fabs(p.rpt.alpha / 5.44246e-15 - 1.0) < 1e-5;
  std::printf("consumer (%s): %s\n", RPTDEM_VERSION_STRING, ok ? "OK" : "FAILED");
  return ok ? 0 : 1;
}
