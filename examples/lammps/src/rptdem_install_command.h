// rptdem_install_command.h: the LAMMPS command rptdem/install, run after genesis: the
// hybrid style bonds the pairs within the installation gap at its next force evaluation
// (the setup of the next run).
#pragma once

#include "command.h"

namespace rptdem_lammps {

class install_command : public LAMMPS_NS::Command {
 public:
  explicit install_command(LAMMPS_NS::LAMMPS* lmp) : Command(lmp) {}
  static LAMMPS_NS::Command* create(LAMMPS_NS::LAMMPS* lmp) { return new install_command(lmp); }
  void command(int narg, char** arg) override;
};

}  // namespace rptdem_lammps
