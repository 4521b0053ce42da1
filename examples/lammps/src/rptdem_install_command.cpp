// rptdem_install_command.cpp: rptdem/install finds the hybrid pair style and arms it.
#include "rptdem_install_command.h"

#include "pair_rptdem_hybrid.h"

#include "error.h"
#include "force.h"

namespace rptdem_lammps {

void install_command::command(int narg, char** /*arg*/) {
  if (narg != 0) error->all(FLERR, "rptdem/install takes no arguments");
  auto* pair = dynamic_cast<pair_rptdem_hybrid*>(force->pair_match("rptdem/hybrid", 1));
  if (pair == nullptr) error->all(FLERR, "rptdem/install needs pair_style rptdem/hybrid");
  pair->request_install();
}

}  // namespace rptdem_lammps
