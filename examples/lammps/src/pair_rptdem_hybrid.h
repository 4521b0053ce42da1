// pair_rptdem_hybrid.h: LAMMPS pair style rptdem/hybrid, the hybrid LM + flat-joint model
// (docs/theory.md §4). Every contact is an LM contact until the command rptdem/install
// (after genesis) bonds the pairs within the installation gap: each gets the LM or a bonded
// flat joint by the pair hash of its two atom ids (fraction lm_fraction, seed), so every
// rank decides the same for a pair without communication. Contacts made later are LM.
//   pair_style rptdem/hybrid lm_fraction seed
//   pair_coeff I J <rptdem/linear words> fj kn ks sigma_c coh phi_deg [rmul L] [g_install G]
// Extra quantities (compute pair rptdem/hybrid): 1 elements broken since the start,
// 2 flat joints with a bonded element, 3 flat-joint contacts, 4 LM contacts.
#pragma once

#include "pair_rptdem_base.h"
#include "rptdem_lammps_hybrid_coeff.h"

#include "rptdem/hybrid/assignment.hpp"

#include <vector>

namespace rptdem_lammps {

class pair_rptdem_hybrid : public pair_rptdem_base {
 public:
  explicit pair_rptdem_hybrid(LAMMPS_NS::LAMMPS* lmp);

  static LAMMPS_NS::Pair* create(LAMMPS_NS::LAMMPS* lmp) { return new pair_rptdem_hybrid(lmp); }

  void compute(int eflag, int vflag) override;
  void settings(int narg, char** arg) override;
  void coeff(int narg, char** arg) override;
  void init_style() override;
  double init_one(int i, int j) override;
  void transfer_history(double* source, double* target) override;

  /// Bond the pairs within the installation gap at the next force evaluation.
  void request_install() { install_pending_ = true; }

  static constexpr int lm_doubles = state_traits::doubles;
  static constexpr int fj_doubles = fj_traits::doubles;
  /// History: the model id, then the law's packed state.
  static constexpr int history_doubles = 1 + (lm_doubles > fj_doubles ? lm_doubles : fj_doubles);

 private:
  struct counts {
    double broken = 0.0, bonded = 0.0, fj = 0.0, lm = 0.0;
  };
  void allocate_coeffs(std::size_t n) override { coeffs_.assign(n, hybrid_coeff{}); }
  /// Energy and virial of the force f on j (i gets -f).
  void tally(int i, int j, const creep_model::kinematics& k, const Eigen::Vector3d& f);
  /// One neighbour pair; returns false if it is no contact (history cleared by the caller).
  bool contact(int i, int j, int* touch, double* history, bool counted, counts& t);

  std::vector<hybrid_coeff> coeffs_;
  rptdem::assignment_params assign_{};
  bool install_pending_ = false;
  bool install_now_ = false;
  bool setup_ = false;
  double dt_now_ = 0.0;
  double time_ = 0.0;
  double broken_ = 0.0;  ///< elements broken on pairs this rank counts
  double pv_[4] = {0.0, 0.0, 0.0, 0.0};
};


}  // namespace rptdem_lammps
