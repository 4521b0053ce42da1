// pair_rptdem_linear.h: LAMMPS pair style rptdem/linear, rptdem's linear contact model
// (PFC-style LM) with RPT creep for finite-size spheres (atom_style sphere, units si).
// Per-contact state lives in a FixNeighHistory, packed by the law's own state traits.
#pragma once

#include "pair.h"
#include "rptdem_lammps_coeff.h"

#include <vector>

namespace LAMMPS_NS {
class FixNeighHistory;
}

namespace rptdem_lammps {

class pair_rptdem_linear : public LAMMPS_NS::Pair {
 public:
  explicit pair_rptdem_linear(LAMMPS_NS::LAMMPS* lmp);
  ~pair_rptdem_linear() override;

  static LAMMPS_NS::Pair* create(LAMMPS_NS::LAMMPS* lmp) { return new pair_rptdem_linear(lmp); }

  void compute(int eflag, int vflag) override;
  void settings(int narg, char** arg) override;
  void coeff(int narg, char** arg) override;
  void init_style() override;
  double init_one(int i, int j) override;
  void reset_dt() override;
  void transfer_history(double* source, double* target) override;
  double atom2cut(int i) override;
  double radii2cut(double r1, double r2) override;

 private:
  void allocate();
  contact_coeff& coeff_of(int itype, int jtype);
  std::string history_fix_id() const;
  std::string dummy_fix_id() const;

  double dt_ = 0.0;
  int ntypes_ = 0;
  std::vector<contact_coeff> coeffs_;  ///< (ntypes+1)^2, symmetric
  std::vector<double> maxrad_;         ///< largest radius per type [m]
  LAMMPS_NS::FixNeighHistory* fix_history_ = nullptr;
};

}  // namespace rptdem_lammps
