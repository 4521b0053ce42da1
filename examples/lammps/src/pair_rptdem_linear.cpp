// pair_rptdem_linear.cpp: the LAMMPS side of rptdem/linear. The law itself is the library's;
// this file maps LAMMPS's neighbour pairs, atoms and history onto it.
//   piece 1 = atom i of the neighbour pair, piece 2 = atom j; the normal points i -> j and
//   the law's force acts on j (i receives the opposite).
#include "pair_rptdem_linear.h"

#include "rptdem/core/kinematics_builders.hpp"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

using namespace LAMMPS_NS;

namespace rptdem_lammps {
namespace {

rptdem::ball<3> ball_of(const Atom& a, int i) {
  rptdem::ball<3> b;
  b.position = Eigen::Vector3d(a.x[i][0], a.x[i][1], a.x[i][2]);
  b.velocity = Eigen::Vector3d(a.v[i][0], a.v[i][1], a.v[i][2]);
  b.spin = Eigen::Vector3d(a.omega[i][0], a.omega[i][1], a.omega[i][2]);
  b.radius = a.radius[i];
  b.mass = a.rmass[i];
  return b;
}

/// The law's result for one contact, with or without creep.
creep_model::result evaluate(contact_coeff& c, const creep_model::state& s,
                             creep_model::kinematics& k) {
  if (!c.creep_on) return plain_model::evaluate(c.plain, s, k);
  apply_kappa(c.creep, k, c.kappa);
  return creep_model::evaluate(c.creep, s, k);
}

void add(double* to, const Eigen::Vector3d& v, double sign) {
  to[0] += sign * v[0];
  to[1] += sign * v[1];
  to[2] += sign * v[2];
}

}  // namespace

pair_rptdem_linear::pair_rptdem_linear(LAMMPS* lmp) : Pair(lmp) {
  single_enable = 0;
  restartinfo = 0;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  // The law's history is not odd under i <-> j (fn, mu_c, creep slip keep their sign).
  nondefault_history_transfer = 1;
  // A placeholder keeps the history fix at this place in the fix list (replaced in
  // init_style, when its size is known to be final).
  modify->add_fix(dummy_fix_id() + " all DUMMY");
}

pair_rptdem_linear::~pair_rptdem_linear() {
  if (copymode) return;
  modify->delete_fix(fix_history_ ? history_fix_id() : dummy_fix_id());
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

std::string pair_rptdem_linear::history_fix_id() const {
  return "NEIGH_HISTORY_RPTDEM" + std::to_string(instance_me);
}
std::string pair_rptdem_linear::dummy_fix_id() const {
  return "NEIGH_HISTORY_RPTDEM_DUMMY" + std::to_string(instance_me);
}

void pair_rptdem_linear::allocate() {
  allocated = 1;
  ntypes_ = atom->ntypes;
  const int n = ntypes_ + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  coeffs_.assign(static_cast<std::size_t>(n * n), contact_coeff{});
  maxrad_.assign(static_cast<std::size_t>(n), 0.0);
}

contact_coeff& pair_rptdem_linear::coeff_of(int itype, int jtype) {
  return coeffs_[static_cast<std::size_t>(itype * (ntypes_ + 1) + jtype)];
}

void pair_rptdem_linear::settings(int narg, char** /*arg*/) {
  if (narg != 0) error->all(FLERR, "pair_style rptdem/linear takes no arguments");
}

void pair_rptdem_linear::coeff(int narg, char** arg) {
  if (narg < 2) error->all(FLERR, "pair_coeff rptdem/linear: missing the two atom types");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  contact_coeff c;
  try {
    c = parse_coeff(std::vector<std::string>(arg + 2, arg + narg));
  } catch (const std::exception& e) {
    error->all(FLERR, e.what());
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      coeffs_[static_cast<std::size_t>(i * (ntypes_ + 1) + j)] = c;
      coeffs_[static_cast<std::size_t>(j * (ntypes_ + 1) + i)] = c;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "pair_coeff rptdem/linear: no type pair in the ranges");
}

void pair_rptdem_linear::init_style() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "pair rptdem/linear requires atom_style sphere (radius, rmass, omega)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair rptdem/linear requires ghost velocities (comm_modify vel yes)");
  if (std::strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "pair rptdem/linear requires units si (the RPT constants are SI)");
  if (domain->dimension != 3) error->all(FLERR, "pair rptdem/linear is 3D only");

  const int irequest = neighbor->request(this, instance_me);
  neighbor->requests[irequest]->size = 1;
  neighbor->requests[irequest]->history = 1;
  dt_ = update->dt;

  if (fix_history_ == nullptr) {
    const std::string cmd = history_fix_id() + " all NEIGH_HISTORY " +
                            std::to_string(state_traits::doubles);
    fix_history_ = static_cast<FixNeighHistory*>(modify->replace_fix(dummy_fix_id(), cmd, 1));
    fix_history_->pair = this;
  }

  // Largest radius per type over all ranks: the neighbour cutoff.
  std::vector<double> local(maxrad_.size(), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    double& r = local[static_cast<std::size_t>(atom->type[i])];
    r = std::max(r, atom->radius[i]);
  }
  MPI_Allreduce(local.data(), maxrad_.data(), static_cast<int>(local.size()), MPI_DOUBLE,
                MPI_MAX, world);
}

double pair_rptdem_linear::init_one(int i, int j) {
  if (setflag[i][j] == 0 && setflag[j][i] == 0)
    error->all(FLERR, "pair rptdem/linear: all type pairs need a pair_coeff");
  return maxrad_[static_cast<std::size_t>(i)] + maxrad_[static_cast<std::size_t>(j)];
}

void pair_rptdem_linear::reset_dt() { dt_ = update->dt; }

double pair_rptdem_linear::atom2cut(int i) { return 2.0 * atom->radius[i]; }
double pair_rptdem_linear::radii2cut(double r1, double r2) { return r1 + r2; }

void pair_rptdem_linear::transfer_history(double* source, double* target) {
  state_traits::pack(state_traits::swap(state_traits::unpack(source)), target);
}

void pair_rptdem_linear::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  // The setup force call must not advance the history (as gran/hooke/history): the law
  // sees dt = 0, so no increment and no relaxation, and nothing is committed.
  const bool setup = update->setupflag != 0;
  const double dt = setup ? 0.0 : dt_;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double** x = atom->x;
  double** f = atom->f;
  double** torque = atom->torque;
  const int* type = atom->type;
  constexpr int nd = state_traits::doubles;
  const double time = update->atime + static_cast<double>(update->ntimestep - update->atimestep) * dt_;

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
      contact_coeff& c = coeff_of(type[i], type[j]);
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

      add(f[i], r.force, -1.0);
      add(torque[i], r.moment1, 1.0);
      if (newton_pair || j < nlocal) {
        add(f[j], r.force, 1.0);
        add(torque[j], r.moment2, 1.0);
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, -r.force[0], -r.force[1],
                     -r.force[2], dx, dy, dz);
    }
  }
}

}  // namespace rptdem_lammps
