// pair_rptdem_base.cpp: the LAMMPS plumbing rptdem's pair styles share.
#include "pair_rptdem_base.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace rptdem_lammps {

pair_rptdem_base::pair_rptdem_base(LAMMPS* lmp, const char* style, int history_doubles)
    : Pair(lmp), style_(style), history_doubles_(history_doubles) {
  single_enable = 0;
  restartinfo = 0;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  // The laws' histories are not odd under i <-> j (normal force, mu, creep slip keep their
  // sign): the styles give LAMMPS the laws' own swap rules.
  nondefault_history_transfer = 1;
  // A placeholder keeps the history fix at this place in the fix list (replaced in
  // init_style).
  modify->add_fix(dummy_fix_id() + " all DUMMY");
}

pair_rptdem_base::~pair_rptdem_base() {
  if (copymode) return;
  modify->delete_fix(fix_history_ ? history_fix_id() : dummy_fix_id());
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

std::string pair_rptdem_base::history_fix_id() const {
  return "NEIGH_HISTORY_RPTDEM" + std::to_string(instance_me);
}
std::string pair_rptdem_base::dummy_fix_id() const {
  return "NEIGH_HISTORY_RPTDEM_DUMMY" + std::to_string(instance_me);
}

void pair_rptdem_base::allocate() {
  allocated = 1;
  ntypes_ = atom->ntypes;
  const int n = ntypes_ + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  allocate_coeffs(static_cast<std::size_t>(n * n));
  maxrad_.assign(static_cast<std::size_t>(n), 0.0);
}

void pair_rptdem_base::type_ranges(int narg, char** arg, int& ilo, int& ihi, int& jlo,
                                   int& jhi) {
  if (narg < 2) error->all(FLERR, fmt::format("pair_coeff {}: missing the two atom types", style_));
  if (!allocated) allocate();
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
}

void pair_rptdem_base::error_no_pairs() {
  error->all(FLERR, fmt::format("pair_coeff {}: no type pair in the ranges", style_));
}

void pair_rptdem_base::error_coeff(const char* what) { error->all(FLERR, what); }

void pair_rptdem_base::init_style() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, fmt::format("pair {} requires atom_style sphere (radius, rmass, omega)",
                                  style_));
  if (comm->ghost_velocity == 0)
    error->all(FLERR, fmt::format("pair {} requires ghost velocities (comm_modify vel yes)",
                                  style_));
  if (std::strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, fmt::format("pair {} requires units si (the RPT constants are SI)",
                                  style_));
  if (domain->dimension != 3) error->all(FLERR, fmt::format("pair {} is 3D only", style_));

  const int irequest = neighbor->request(this, instance_me);
  neighbor->requests[irequest]->size = 1;
  neighbor->requests[irequest]->history = 1;
  dt_ = update->dt;

  if (fix_history_ == nullptr) {
    const std::string cmd =
        history_fix_id() + " all NEIGH_HISTORY " + std::to_string(history_doubles_);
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

double pair_rptdem_base::radius_cutoff(int i, int j) {
  if (setflag[i][j] == 0 && setflag[j][i] == 0)
    error->all(FLERR, fmt::format("pair {}: all type pairs need a pair_coeff", style_));
  return maxrad_[static_cast<std::size_t>(i)] + maxrad_[static_cast<std::size_t>(j)];
}

void pair_rptdem_base::reset_dt() { dt_ = update->dt; }

double pair_rptdem_base::atom2cut(int i) { return 2.0 * atom->radius[i]; }
double pair_rptdem_base::radii2cut(double r1, double r2) { return r1 + r2; }

double pair_rptdem_base::step_time() const {
  return update->atime + static_cast<double>(update->ntimestep - update->atimestep) * dt_;
}

}  // namespace rptdem_lammps
