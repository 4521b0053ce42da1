// rptdem_lmp_main.cpp: a LAMMPS executable that also knows rptdem's pair styles and the
// command rptdem/install. It runs
// like `lmp` (-in FILE, -log, -var, ... are LAMMPS's own flags); they are entered in
// LAMMPS's style and command maps before the input is read, since Debian's LAMMPS has no
// plugins.
#include "pair_rptdem_hybrid.h"
#include "pair_rptdem_linear.h"
#include "rptdem_install_command.h"

#include "force.h"
#include "input.h"
#include "lammps.h"

#include <mpi.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    (*lmp->force->pair_map)["rptdem/linear"] = &rptdem_lammps::pair_rptdem_linear::create;
    (*lmp->force->pair_map)["rptdem/hybrid"] = &rptdem_lammps::pair_rptdem_hybrid::create;
    (*lmp->input->command_map)["rptdem/install"] = &rptdem_lammps::install_command::create;
    lmp->input->file();
    delete lmp;
  }
  MPI_Finalize();
  return 0;
}
