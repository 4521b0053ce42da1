// rptdem_lmp_main.cpp: a LAMMPS executable that also knows rptdem's pair styles. It runs
// like `lmp` (-in FILE, -log, -var, ... are LAMMPS's own flags); the styles are entered in
// LAMMPS's pair style map before the input is read, since Debian's LAMMPS has no plugins.
#include "pair_rptdem_linear.h"

#include "force.h"
#include "input.h"
#include "lammps.h"

#include <mpi.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    (*lmp->force->pair_map)["rptdem/linear"] = &rptdem_lammps::pair_rptdem_linear::create;
    lmp->input->file();
    delete lmp;
  }
  MPI_Finalize();
  return 0;
}
