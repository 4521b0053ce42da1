// pair_rptdem_linear.cpp: the LAMMPS side of rptdem/linear. The law itself is the library's;
// this file maps LAMMPS's neighbour pairs, atoms and history onto it.
//   piece 1 = atom i of the neighbour pair, piece 2 = atom j; the normal points i -> j and
//   the law's force acts on j (i receives the opposite).
#include "pair_rptdem_linear.h"

#include "rptdem_lammps_atoms.h"

#include "atom.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <stdexcept>
#include <string>

using namespace LAMMPS_NS;

namespace rptdem_lammps {
namespace {

/// The law's result for one contact, with or without creep.
creep_model::result evaluate(contact_coeff& c, const creep_model::state& s,
                             creep_model::kinematics& k) {
  if (!c.creep_on) return plain_model::evaluate(c.plain, s, k);
  apply_kappa(k, c.kappa);
  return creep_model::evaluate(c.creep, s, k);
}

}  // namespace

pair_rptdem_linear::pair_rptdem_linear(LAMMPS* lmp)
    : pair_rptdem_base(lmp, "rptdem/linear", state_traits::doubles) {}

void pair_rptdem_linear::settings(int narg, char** /*arg*/) {
  if (narg != 0) error->all(FLERR, "pair_style rptdem/linear takes no arguments");
}

void pair_rptdem_linear::coeff(int narg, char** arg) {
  read_coeff(narg, arg, coeffs_,
             [](const std::vector<std::string>& w) { return parse_coeff(w); });
}

double pair_rptdem_linear::init_one(int i, int j) { return radius_cutoff(i, j); }

void pair_rptdem_linear::transfer_history(double* source, double* target) {
  state_traits::pack(state_traits::swap(state_traits::unpack(source)), target);
}

void pair_rptdem_linear::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  // The setup force call must not advance the history (as gran/hooke/history): the law
  // sees dt = 0, so no increment and no relaxation, and nothing is committed.
  const bool setup = update->setupflag != 0;
  const double dt = setup ? 0.0 : dt_;
  const double time = step_time();
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double** x = atom->x;
  const int* type = atom->type;
  constexpr int nd = state_traits::doubles;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int* jlist = list->firstneigh[i];
    int* touch = fix_history_->firstflag[i];
    double* all_history = fix_history_->firstvalue[i];
    const rptdem::ball<3> bi = ball_of(*atom, i);

    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double* history = &all_history[nd * jj];
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double radsum = atom->radius[i] + atom->radius[j];
      if (dx * dx + dy * dy + dz * dz >= radsum * radsum) {
        touch[jj] = 0;
        std::fill(history, history + nd, 0.0);
        continue;
      }
      contact_coeff& c = coeffs_[pair_index(type[i], type[j])];
      creep_model::kinematics k = rptdem::ball_ball(bi, ball_of(*atom, j), dt, time);
      const bool is_new = touch[jj] == 0;
      const creep_model::state s =
          is_new ? creep_model::initial(c.creep, k) : state_traits::unpack(history);
      const creep_model::result r = evaluate(c, s, k);
      if (!setup) {
        state_traits::pack(r.next, history);
      } else if (is_new) {
        state_traits::pack(s, history);
      }
      touch[jj] = 1;

      apply(*atom, i, j, newton_pair || j < nlocal, r);
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, -r.force[0], -r.force[1],
                     -r.force[2], dx, dy, dz);
    }
  }
}

}  // namespace rptdem_lammps
