// pair_rptdem_hybrid.cpp: the LAMMPS side of rptdem/hybrid (conventions as rptdem/linear:
// piece 1 = atom i, piece 2 = atom j, the law's force acts on j).
#include "pair_rptdem_hybrid.h"

#include "rptdem_lammps_atoms.h"

#include "atom.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <stdexcept>
#include <string>

using namespace LAMMPS_NS;

namespace rptdem_lammps {
namespace {

constexpr double lm_id = rptdem::default_model_id;    // law 0 of the pair hash: the LM
constexpr double fj_id = rptdem::alternate_model_id;  // law 1: the flat joint

creep_model::result evaluate_lm(hybrid_coeff& c, const creep_model::state& s,
                                creep_model::kinematics& k) {
  if (!c.lm.creep_on) return plain_model::evaluate(c.lm.plain, s, k);
  apply_kappa(k, c.lm.kappa);
  return creep_model::evaluate(c.lm.creep, s, k);
}

fj_creep_model::result evaluate_fj(hybrid_coeff& c, const fj_creep_model::state& s,
                                   fj_creep_model::kinematics& k) {
  if (!c.lm.creep_on) return fj_plain_model::evaluate(c.fj_plain, s, k);
  apply_kappa(k, c.lm.kappa);
  return fj_creep_model::evaluate(c.fj_creep, s, k);
}

/// A bonded flat joint installed now, carrying the force `f` on piece 2 [N] (the LM force
/// it replaces, so installation does not unload the assembly).
fj_creep_model::state install_fj(const hybrid_coeff& c, const fj_creep_model::kinematics& k,
                                 const Eigen::Vector3d& f) {
  fj_creep_model::install in = rptdem::default_install<3>(c.fj_plain);
  in.init_force = f;
  return fj_creep_model::initial(c.fj_creep, k, in);
}

}  // namespace

pair_rptdem_hybrid::pair_rptdem_hybrid(LAMMPS* lmp)
    : pair_rptdem_base(lmp, "rptdem/hybrid", history_doubles) {
  beyond_contact = 1;  // a bonded flat joint holds its pair apart (tension)
  nextra = 4;
  pvector = pv_;
}

void pair_rptdem_hybrid::settings(int narg, char** arg) {
  if (narg != 2)
    error->all(FLERR, "pair_style rptdem/hybrid: expected lm_fraction seed");
  assign_.fraction = utils::numeric(FLERR, arg[0], false, lmp);
  const bigint seed = utils::bnumeric(FLERR, arg[1], false, lmp);
  if (seed < 0)
    error->all(FLERR, fmt::format("pair_style rptdem/hybrid: seed = {} must be >= 0", seed));
  assign_.seed = static_cast<std::uint64_t>(seed);
  try {
    assign_.validate();
  } catch (const std::exception& e) {
    error->all(FLERR, e.what());
  }
}

void pair_rptdem_hybrid::coeff(int narg, char** arg) {
  read_coeff(narg, arg, coeffs_,
             [](const std::vector<std::string>& w) { return parse_hybrid_coeff(w); });
}

void pair_rptdem_hybrid::init_style() {
  pair_rptdem_base::init_style();
  // Size neighbour lists reach radsum + skin: the installation gap must fit in the skin.
  for (const hybrid_coeff& c : coeffs_)
    if (c.fj_plain.g_install > neighbor->skin)
      error->all(FLERR, fmt::format("pair rptdem/hybrid: fj g_install = {} m exceeds the "
                                    "neighbor skin {} m", c.fj_plain.g_install, neighbor->skin));
}

double pair_rptdem_hybrid::init_one(int i, int j) { return radius_cutoff(i, j); }

void pair_rptdem_hybrid::transfer_history(double* source, double* target) {
  target[0] = source[0];
  if (source[0] == fj_id) {
    fj_traits::pack(fj_traits::swap(fj_traits::unpack(source + 1)), target + 1);
  } else {
    state_traits::pack(state_traits::swap(state_traits::unpack(source + 1)), target + 1);
  }
}

void pair_rptdem_hybrid::tally(int i, int j, const creep_model::kinematics& k,
                               const Eigen::Vector3d& f) {
  if (!evflag) return;
  const Eigen::Vector3d del = k.branch2 - k.branch1;  // x_i - x_j
  ev_tally_xyz(i, j, atom->nlocal, force->newton_pair, 0.0, 0.0, -f[0], -f[1], -f[2], del[0],
               del[1], del[2]);
}

bool pair_rptdem_hybrid::contact(int i, int j, int* touch, double* h, bool counted,
                                 counts& t) {
  hybrid_coeff& c = coeffs_[pair_index(atom->type[i], atom->type[j])];
  creep_model::kinematics k = rptdem::ball_ball(ball_of(*atom, i), ball_of(*atom, j), dt_now_,
                                                time_);
  const bool known = *touch != 0;
  bool is_new = !known;
  double model = known ? h[0] : lm_id;
  creep_model::state lm = known && model == lm_id ? state_traits::unpack(h + 1)
                                                  : creep_model::initial(c.lm.creep, k);
  fj_creep_model::state fj{};
  if (known && model == fj_id) fj = fj_traits::unpack(h + 1);

  if (install_now_ && model == lm_id && k.gap <= c.fj_plain.g_install) {
    const rptdem::pair_hash_assignment assign(assign_);
    if (assign.assign(static_cast<std::uint64_t>(atom->tag[i]),
                      static_cast<std::uint64_t>(atom->tag[j])) == rptdem::alternate_model_id) {
      creep_model::kinematics k0 = k;
      k0.dt = 0.0;
      const Eigen::Vector3d f =
          k.gap < 0.0 ? evaluate_lm(c, lm, k0).force : Eigen::Vector3d::Zero();
      fj = install_fj(c, k, f);
      model = fj_id;
      is_new = true;
    }
  }

  if (model == lm_id) {
    if (k.gap >= 0.0) return false;
    const creep_model::result r = evaluate_lm(c, lm, k);
    if (!setup_ || is_new) state_traits::pack(setup_ ? lm : r.next, h + 1);
    tally(i, j, k, r.force);
    apply(*atom, i, j, force->newton_pair || j < atom->nlocal, r);
    if (counted) t.lm += 1.0;
  } else {
    const fj_creep_model::result r = evaluate_fj(c, fj, k);
    if (!setup_ || is_new) fj_traits::pack(setup_ ? fj : r.next, h + 1);
    tally(i, j, k, r.force);
    apply(*atom, i, j, force->newton_pair || j < atom->nlocal, r);
    if (counted) {
      if (!setup_) t.broken += r.break_count;
      t.fj += 1.0;
      if (r.bonded > 0) t.bonded += 1.0;
    }
    if (r.deletable && !setup_) return false;
  }
  h[0] = model;
  *touch = 1;
  return true;
}

void pair_rptdem_hybrid::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  setup_ = update->setupflag != 0;  // setup: dt = 0, nothing committed (see rptdem/linear)
  dt_now_ = setup_ ? 0.0 : dt_;
  time_ = step_time();
  install_now_ = install_pending_;
  const int nlocal = atom->nlocal;
  const tagint* tag = atom->tag;
  counts t;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int* touch = fix_history_->firstflag[i];
    double* all_history = fix_history_->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      double* h = &all_history[history_doubles * jj];
      // A pair both ranks see (newton off, j a ghost) is counted by one of them.
      const bool counted = force->newton_pair || j < nlocal || tag[i] < tag[j];
      if (!contact(i, j, &touch[jj], h, counted, t)) {
        touch[jj] = 0;
        std::fill(h, h + history_doubles, 0.0);
      }
    }
  }
  install_pending_ = false;
  install_now_ = false;
  broken_ += t.broken;
  pv_[0] = broken_;
  pv_[1] = t.bonded;
  pv_[2] = t.fj;
  pv_[3] = t.lm;
}

}  // namespace rptdem_lammps
