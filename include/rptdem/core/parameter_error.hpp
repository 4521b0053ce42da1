// rptdem/core/parameter_error.hpp: the one exception type for bad input, and the checks
// every validate() uses, so that each message names the parameter, its value and its unit.
#pragma once

#include "rptdem/core/bounds.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rptdem {

/// Thrown by validate(): `what()` reads
/// "rptdem: parameter 'kn' = -1 [N/m] is invalid: must be > 0".
class parameter_error : public std::invalid_argument {
 public:
  parameter_error(std::string_view name, double value, std::string_view unit,
                  std::string_view requirement)
      : std::invalid_argument(format(name, value, unit, requirement)), name_(name) {}

  /// The offending parameter's name, e.g. "kn" or "rpt.beta".
  const std::string& name() const noexcept { return name_; }

 private:
  static std::string format(std::string_view name, double value, std::string_view unit,
                            std::string_view requirement) {
    std::ostringstream os;
    os << "rptdem: parameter '" << name << "' = " << std::setprecision(10) << value << " ["
       << unit << "] is invalid: " << requirement;
    return os.str();
  }
  std::string name_;
};

namespace check {

inline void finite(std::string_view name, double v, std::string_view unit) {
  if (!std::isfinite(v)) throw parameter_error(name, v, unit, "must be finite");
}
inline void positive(std::string_view name, double v, std::string_view unit) {
  finite(name, v, unit);
  if (!(v > 0.0)) throw parameter_error(name, v, unit, "must be > 0");
}
inline void non_negative(std::string_view name, double v, std::string_view unit) {
  finite(name, v, unit);
  if (!(v >= 0.0)) throw parameter_error(name, v, unit, "must be >= 0");
}
inline void in_range(std::string_view name, double v, std::string_view unit, double lo,
                     double hi) {
  finite(name, v, unit);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream os;
    os << "must lie in [" << lo << ", " << hi << "]";
    throw parameter_error(name, v, unit, os.str());
  }
}
/// An enumerator must be one of the first `count` values (guards casts from integers).
template <class Enum>
inline void enumerator(std::string_view name, Enum e, int count) {
  const int v = static_cast<int>(e);
  if (v < 0 || v >= count) {
    std::ostringstream os;
    os << "is not a known enumerator (0.." << count - 1 << ")";
    throw parameter_error(name, static_cast<double>(v), "-", os.str());
  }
}

/// A law's deformability, given either as E* and kappa* (emod != 0) or as the stiffnesses
/// kn and ks themselves, in [k_min, k_max] of k_unit; E* and kappa* within rptdem::bounds.
inline void deformability(double emod, double kratio, double kn, double ks,
                          std::string_view k_unit, double k_min, double k_max) {
  if (emod != 0.0) {
    positive("emod", emod, "Pa");
    in_range("emod", emod, "Pa", bounds::modulus_min, bounds::modulus_max);
    in_range("kratio", kratio, "-", bounds::ratio_min, bounds::ratio_max);
    return;
  }
  positive("kn", kn, k_unit);
  in_range("kn", kn, k_unit, k_min, k_max);
  positive("ks", ks, k_unit);
  in_range("ks", ks, k_unit, k_min, k_max);
}

}  // namespace check
}  // namespace rptdem
