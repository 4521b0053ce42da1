// rptdem_lammps_coeff.cpp: parsing of the pair_coeff words of rptdem/linear.
#include "rptdem_lammps_coeff.h"

#include "rptdem/kinetics/presets.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rptdem_lammps {
namespace {

[[noreturn]] void fail(const std::string& what, const char* style = "rptdem/linear") {
  throw std::invalid_argument(std::string("pair_coeff ") + style + ": " + what);
}

double number(const std::vector<std::string>& w, std::size_t i, const char* name,
              const char* unit) {
  return coeff_number(w, i, name, unit);
}

/// Reads the RPT set starting at w[i]; returns the index after it.
std::size_t read_rpt(const std::vector<std::string>& w, std::size_t i, contact_coeff& c) {
  if (i >= w.size()) fail("missing RPT set (slate, pseudo_rock, none or eyring dF T lambda n1)");
  const std::string& name = w[i];
  c.rpt_name = name;
  if (name == "none") {
    c.creep_on = false;
    return i + 1;
  }
  c.creep_on = true;
  if (name == "slate") {
    c.creep.rpt = rptdem::presets::slate();
    return i + 1;
  }
  if (name == "pseudo_rock") {
    c.creep.rpt = rptdem::presets::pseudo_rock();
    return i + 1;
  }
  if (name == "eyring") {
    const rptdem::eyring_params e{number(w, i + 1, "dF", "J/mol"), number(w, i + 2, "T", "K"),
                                  number(w, i + 3, "lambda", "m"),
                                  number(w, i + 4, "n1", "1/N")};
    c.creep.rpt = rptdem::make_rpt(e);
    return i + 5;
  }
  fail("RPT set '" + name + "' is unknown (slate, pseudo_rock, none or eyring dF T lambda n1)");
}

void read_options(const std::vector<std::string>& w, std::size_t i, contact_coeff& c) {
  while (i < w.size()) {
    if (w[i] == "kappa") {
      c.kappa = number(w, i + 1, "kappa", "-");
      if (c.kappa < 0.0) fail("kappa = " + w[i + 1] + " [-] must be >= 0");
      i += 2;
    } else if (w[i] == "damp") {
      c.plain.beta_n = number(w, i + 1, "beta_n", "-");
      c.plain.beta_s = number(w, i + 2, "beta_s", "-");
      i += 3;
    } else {
      fail("unknown keyword '" + w[i] + "' (kappa K, damp beta_n beta_s)");
    }
  }
}

}  // namespace

double coeff_number(const std::vector<std::string>& w, std::size_t i, const char* name,
                    const char* unit, const char* style) {
  if (i >= w.size()) fail(std::string("missing ") + name + " [" + unit + "]", style);
  const char* s = w[i].c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    fail(std::string(name) + " = '" + w[i] + "' [" + unit + "] is not a finite number", style);
  return v;
}

contact_coeff parse_coeff(const std::vector<std::string>& w) {
  contact_coeff c;
  c.plain.kn = number(w, 0, "kn", "N/m");
  c.plain.ks = number(w, 1, "ks", "N/m");
  c.plain.mu = number(w, 2, "mu", "-");
  const std::size_t next = read_rpt(w, 3, c);
  read_options(w, next, c);
  if (c.kappa == 0.0) c.creep_on = false;  // no RPT time passes: the law without creep
  const auto rpt = c.creep.rpt;
  static_cast<rptdem::linear_params_base&>(c.creep) = c.plain;
  c.creep.rpt = rpt;
  c.plain.validate();
  if (c.creep_on) c.creep.validate();
  return c;
}

}  // namespace rptdem_lammps
