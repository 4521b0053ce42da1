// creep_signature/requirements.cpp: see requirements.hpp.
#include "creep_signature/requirements.hpp"

#include "creep_signature/stress_trends.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <system_error>

namespace rptdem::tools {
namespace {

struct named {
  const char* name;
  signature sig;
};
constexpr named names[] = {
    {"primary", signature::primary},
    {"secondary", signature::secondary},
    {"tertiary", signature::tertiary},
    {"failure", signature::failure},
    {"crack-burst", signature::crack_burst},
    {"damage-correlation", signature::damage_correlation},
    {"hold-coupling", signature::hold_coupling},
    {"creep-per-step", signature::creep_per_step},
    {"stress-exponent", signature::stress_exponent},
};

// The first criteria's names, and why they went (theory §7.2.4).
struct retired {
  const char* name;
  const char* replacement;
  const char* why;
};
constexpr retired retired_names[] = {
    {"stress-dependence", "stress-exponent",
     "ln(rate_min) linear in stress is not a prediction of this model (theory §7.2.4); "
     "theory §7.2.2 (ii') asks the log-creep coefficient per MPa of load step to follow "
     "sigma^n with n >= 2"},
    {"creep-strain-increasing", "creep-per-step",
     "creep strain over all stages need not grow with stress after a larger first load step "
     "(theory §7.2.4); theory §7.2.2 (i') asks creep strain per MPa of load step to rise "
     "over the equal-step stages"},
};

[[noreturn]] void bad(const std::string& spec, const std::string& why) {
  throw input_error("bad --require '" + spec + "': " + why);
}

// A whole integer within the stage ids a history can hold (+-1e15, history.hpp), so that
// no range arithmetic below can overflow.
bool parse_long(const std::string& s, long& v) {
  const char* last = s.data() + s.size();
  const auto r = std::from_chars(s.data(), last, v);
  return r.ec == std::errc() && r.ptr == last && v >= -1000000000000000L &&
         v <= 1000000000000000L;
}

stage_selector parse_item(const std::string& spec, const std::string& item) {
  stage_selector sel;
  if (item == "all") return sel;
  if (item == "first") return {stage_selector::kind::first, 0, 0};
  if (item == "last") return {stage_selector::kind::last, 0, 0};
  long lo = 0, hi = 0;
  // A range "a-b": the '-' after the first character (so "-1" stays a number).
  const auto dash = item.find('-', 1);
  if (dash == std::string::npos) {
    if (!parse_long(item, lo)) bad(spec, "stage '" + item + "' is not an integer");
    hi = lo;
  } else if (!parse_long(item.substr(0, dash), lo) || !parse_long(item.substr(dash + 1), hi)) {
    bad(spec, "stage range '" + item + "' is not N-M");
  }
  if (hi < lo) bad(spec, "stage range '" + item + "' is empty");
  if (hi - lo > 100000) bad(spec, "stage range '" + item + "' is too large");
  return {stage_selector::kind::id_range, lo, hi};
}

// Whether the signature is present in an analysed stage; nullopt-like: `known` false when
// the stage could not be analysed for it.
bool present(signature sig, const stage_result& s, bool& known) {
  auto judged = [&](bool evaluated, bool value) {
    known = s.analysed && evaluated;
    return value;
  };
  switch (sig) {
    case signature::primary: return judged(s.primary.evaluated, s.primary.pass);
    case signature::secondary: return judged(s.secondary.evaluated, s.secondary.pass);
    case signature::tertiary: return judged(s.tertiary.evaluated, s.tertiary.pass);
    case signature::failure:
      known = s.analysed || s.failure.failed;  // a flagged failure needs no rates
      return s.failure.failed;
    case signature::crack_burst: return judged(s.cracks.evaluated, s.cracks.burst);
    case signature::damage_correlation:
      return judged(s.coupling.evaluated, s.coupling.correlated);
    case signature::hold_coupling: return judged(s.coupling.evaluated, s.coupling.hold_coupled);
    default: known = false; return false;
  }
}

}  // namespace

const char* to_string(signature s) {
  for (const auto& n : names)
    if (n.sig == s) return n.name;
  return "unknown";
}

bool is_global(signature s) {
  return s == signature::creep_per_step || s == signature::stress_exponent;
}

requirement parse_requirement(const std::string& spec) {
  requirement r;
  r.spec = spec;
  const auto colon = spec.find(':');
  std::string name = spec.substr(0, colon);
  if (name.rfind("no-", 0) == 0) {
    r.negated = true;
    name = name.substr(3);
  }
  for (const auto& old : retired_names)
    if (name == old.name)
      bad(spec, "'" + name + "' is retired: " + old.why + "; use " + old.replacement);
  const auto it = std::find_if(std::begin(names), std::end(names),
                               [&](const named& n) { return name == n.name; });
  if (it == std::end(names)) {
    std::string known;
    for (const auto& n : names) known += std::string(known.empty() ? "" : ", ") + n.name;
    bad(spec, "unknown signature '" + name + "' (known: " + known + ", each optionally no-)");
  }
  r.sig = it->sig;
  if (is_global(r.sig) && colon == std::string::npos) return r;  // over every stage
  if (colon == std::string::npos || colon + 1 == spec.size())
    bad(spec, "stages missing (e.g. " + std::string(it->name) + ":0-3)");
  std::string list = spec.substr(colon + 1);
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const auto comma = list.find(',', pos);
    const std::string item = list.substr(pos, comma == std::string::npos ? std::string::npos
                                                                          : comma - pos);
    r.stages.push_back(parse_item(spec, item));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return r;
}

requirement_result check(const requirement& r, const analysis_result& a) {
  requirement_result out;
  out.req = r;
  auto trend_met = [&](const stress_trend_result& t) {
    const bool value = r.sig == signature::creep_per_step ? t.creep_pass : t.exponent_pass;
    return t.evaluated && (value != r.negated);
  };
  if (is_global(r.sig) && r.stages.empty()) {
    out.met = trend_met(a.trends);
    return out;
  }
  std::set<long> want, have;
  for (const auto& s : a.stages) have.insert(s.id);
  for (const auto& sel : r.stages) {
    switch (sel.k) {
      case stage_selector::kind::all: want.insert(have.begin(), have.end()); break;
      case stage_selector::kind::first:
        if (!have.empty()) want.insert(*have.begin());
        break;
      case stage_selector::kind::last:
        if (!have.empty()) want.insert(*have.rbegin());
        break;
      case stage_selector::kind::id_range:
        for (long id = sel.lo; id <= sel.hi; ++id) {
          if (have.count(id)) {
            want.insert(id);
          } else {
            out.missing_stages.push_back(id);
          }
        }
        break;
    }
  }
  out.stages.assign(want.begin(), want.end());
  if (is_global(r.sig)) {
    if (!a.trends.evaluated) return out;  // no stress column: not met
    out.trend = stress_trends(a.stages, a.options, out.stages);
    out.met = !out.stages.empty() && out.missing_stages.empty() && trend_met(*out.trend);
    return out;
  }
  for (const auto& s : a.stages) {
    if (!want.count(s.id)) continue;
    bool known = false;
    const bool p = present(r.sig, s, known);
    if (!known) {
      out.unanalysed_stages.push_back(s.id);
    } else if (p == r.negated) {
      out.failed_stages.push_back(s.id);
    }
  }
  out.met = !out.stages.empty() && out.failed_stages.empty() && out.missing_stages.empty() &&
            out.unanalysed_stages.empty();
  return out;
}

}  // namespace rptdem::tools
