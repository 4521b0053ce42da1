// pair_rptdem_linear.h: LAMMPS pair style rptdem/linear, rptdem's linear contact model
// (PFC-style LM) with RPT creep for finite-size spheres (atom_style sphere, units si).
// Per-contact state lives in a FixNeighHistory, packed by the law's own state traits.
#pragma once

#include "pair_rptdem_base.h"
#include "rptdem_lammps_coeff.h"

#include <vector>

namespace rptdem_lammps {

class pair_rptdem_linear : public pair_rptdem_base {
 public:
  explicit pair_rptdem_linear(LAMMPS_NS::LAMMPS* lmp);

  static LAMMPS_NS::Pair* create(LAMMPS_NS::LAMMPS* lmp) { return new pair_rptdem_linear(lmp); }

  void compute(int eflag, int vflag) override;
  void settings(int narg, char** arg) override;
  void coeff(int narg, char** arg) override;
  double init_one(int i, int j) override;
  void transfer_history(double* source, double* target) override;

 private:
  void allocate_coeffs(std::size_t n) override { coeffs_.assign(n, contact_coeff{}); }

  std::vector<contact_coeff> coeffs_;  ///< (ntypes+1)^2, symmetric
};

}  // namespace rptdem_lammps
