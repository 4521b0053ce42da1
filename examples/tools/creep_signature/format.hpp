// creep_signature/format.hpp: numbers in the checker's notes and messages, 6 significant
// digits.
#pragma once

#include <sstream>
#include <string>

namespace rptdem::tools {

inline std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace rptdem::tools
