// rptdem/core/energy.hpp: per-call energy bookkeeping of a contact (theory §2.7).
// Stored energy is a value of the new state; dissipations are this step's increments, so
// the host sums them (the law keeps no running totals of its own).
#pragma once

namespace rptdem {

struct contact_energy {
  double strain = 0.0;   ///< elastic energy stored after the step [J]
  double slip = 0.0;     ///< dissipated by Coulomb sliding during the step [J]
  double creep = 0.0;    ///< dissipated by RPT relaxation during the step [J]
  double dashpot = 0.0;  ///< dissipated by dashpots during the step [J]
};

}  // namespace rptdem
