// creep_signature/history.cpp: CSV reading (see history.hpp).
#include "creep_signature/history.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <sstream>

namespace rptdem::tools {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
/// Largest stage id: integers up to here are exact in a double and fit in a long.
constexpr double max_stage_id = 1e15;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string unquote(std::string s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream is(line);
  while (std::getline(is, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();  // trailing empty field
  return out;
}

// strtod accepts "nan", "inf" and "1e-3"; anything else (or trailing junk) is NaN.
double parse(const std::string& raw) {
  const std::string s = unquote(raw);
  if (s.empty()) return nan;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') {
    if (s == "true" || s == "True" || s == "TRUE") return 1.0;
    if (s == "false" || s == "False" || s == "FALSE") return 0.0;
    return nan;
  }
  return v;
}

bool skip(const std::string& line) {
  const std::string s = trim(line);
  return s.empty() || s.front() == '#';
}

}  // namespace

std::size_t table::index_of(const std::string& name, const std::string& role) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return c;
  std::ostringstream os;
  os << "column '" << name << "' for " << role << " not found; available columns:";
  for (const auto& n : names) os << " '" << n << "'";
  throw input_error(os.str());
}

table read_csv(std::istream& in, const std::string& source) {
  table t;
  std::string line;
  bool have_header = false;
  while (std::getline(in, line)) {
    if (skip(line)) continue;
    const auto fields = split(line);
    if (!have_header) {
      for (const auto& f : fields) t.names.push_back(unquote(f));
      t.columns.resize(t.names.size());
      have_header = true;
      continue;
    }
    if (fields.size() != t.names.size()) ++t.malformed_rows;
    for (std::size_t c = 0; c < t.names.size(); ++c)
      t.columns[c].push_back(c < fields.size() ? parse(fields[c]) : nan);
    ++t.rows;
  }
  if (!have_header) throw input_error(source + ": no header line (the file is empty or holds only comments)");
  return t;
}

table read_csv_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw input_error("history file '" + path + "' is a directory, not a CSV file");
  std::ifstream f(path);
  if (!f) throw input_error("cannot open history file '" + path + "'");
  return read_csv(f, path);
}

history make_history(const table& t, const column_names& names) {
  history h;
  h.columns = names;
  h.rows_read = t.rows;
  h.malformed_rows = t.malformed_rows;
  const auto& time = t.columns[t.index_of(names.time, "time (--time)")];
  const auto& strain = t.columns[t.index_of(names.strain, "strain (--strain)")];
  const std::vector<double>* stage = nullptr;
  if (!names.stage.empty()) stage = &t.columns[t.index_of(names.stage, "stage (--stage; --single-stage if there is none)")];
  auto optional = [&](const std::string& name, const char* role) -> const std::vector<double>* {
    return name.empty() ? nullptr : &t.columns[t.index_of(name, role)];
  };
  const auto* flag = optional(names.failure_flag, "the failure flag (--failure-column)");
  const auto* cracks = optional(names.cracks, "the crack count (--cracks)");
  const auto* stress = optional(names.stress, "the stress (--stress)");
  const auto* target = optional(names.stress_target, "the stress target (--stress-target)");
  const auto* unbalanced = optional(names.unbalanced, "the unbalanced-force ratio (--unbalanced)");
  const auto* kappa = optional(names.kappa, "kappa (--kappa)");

  for (std::size_t r = 0; r < t.rows; ++r) {
    const double st = stage ? (*stage)[r] : 0.0;
    if (!std::isfinite(time[r]) || std::isnan(strain[r]) || !std::isfinite(st)) {
      ++h.rows_dropped;
      continue;
    }
    const double id = std::round(st);
    if (std::abs(st - id) > 1e-9 * std::max(1.0, std::abs(st))) {
      std::ostringstream os;
      os << "column '" << names.stage << "' (stage) holds the non-integer value " << st
         << " in data row " << r + 1;
      throw input_error(os.str());
    }
    if (std::abs(id) > max_stage_id) {  // also where a long would not hold it exactly
      std::ostringstream os;
      os << "column '" << names.stage << "' (stage) holds the value " << st << " in data row "
         << r + 1 << ": stage ids must lie in [-" << max_stage_id << ", " << max_stage_id << "]";
      throw input_error(os.str());
    }
    h.time.push_back(time[r]);
    h.strain.push_back(strain[r]);
    h.stage.push_back(static_cast<long>(id));
    if (flag) h.failure_flag.push_back((*flag)[r]);
    if (cracks) h.cracks.push_back((*cracks)[r]);
    if (stress) h.stress.push_back((*stress)[r]);
    if (target) h.stress_target.push_back((*target)[r]);
    if (unbalanced) h.unbalanced.push_back((*unbalanced)[r]);
    if (kappa) h.kappa.push_back((*kappa)[r]);
  }
  if (h.time.empty())
    throw input_error("no usable row: every row has a NaN or empty '" + names.time + "', '" +
                      names.strain + "'" + (stage ? " or '" + names.stage + "'" : std::string()) +
                      " value");
  return h;
}

}  // namespace rptdem::tools
