// Schema, layered resolution and TOML round trip of the engine's configuration.
#include "io/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rptdem::io {

namespace fs = std::filesystem;

std::string_view type_name(value_type t) noexcept {
  switch (t) {
    case value_type::real: return "double";
    case value_type::integer: return "int";
    case value_type::boolean: return "bool";
    case value_type::string: return "string";
    case value_type::real_array: return "array of double";
  }
  return "?";
}

namespace {

constexpr std::string_view reserved_table = "preset";
// A preset's one-line description: a key of its table that configures nothing.
constexpr std::string_view description_key = "description";

value_type type_of(const value& v) { return static_cast<value_type>(v.index()); }

// Equal values, bit for bit for doubles (NaN equals NaN, -0 differs from 0): what a run that
// resumes from a checkpoint needs to reproduce the uninterrupted run.
bool same_value(const value& a, const value& b) {
  if (a.index() != b.index()) return false;
  const auto same_bits = [](double x, double y) {
    return std::memcmp(&x, &y, sizeof x) == 0;
  };
  if (const auto* x = std::get_if<double>(&a)) return same_bits(*x, std::get<double>(b));
  if (const auto* x = std::get_if<std::vector<double>>(&a)) {
    const auto& y = std::get<std::vector<double>>(b);
    return x->size() == y.size() && std::equal(x->begin(), x->end(), y.begin(), same_bits);
  }
  return a == b;
}

// Other control characters as \uXXXX; "" leaves the character as it is.
std::string toml_control_escape(unsigned char c) {
  if (c >= 0x20 && c != 0x7f) return "";
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\u%04x", c);
  return buf;
}

std::string toml_string_literal(std::string_view s) {
  return "\"" +
         escape_chars(s, {{'"', "\\\""}, {'\\', "\\\\"}, {'\n', "\\n"}, {'\t', "\\t"}, {'\r', "\\r"}},
                      toml_control_escape) +
         "\"";
}

// TOML needs a '.' or exponent to read a number back as a float.
std::string toml_double(double d) {
  std::string s = format_double(d);
  if (s.find_first_of(".eEn") == std::string::npos && s != "inf" && s != "-inf") s += ".0";
  return s;
}


std::string_view toml_type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "int";
    case toml::node_type::floating_point: return "double";
    case toml::node_type::boolean: return "bool";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    default: return "nothing";
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string from(std::string_view origin) { return " (from " + std::string(origin) + ")"; }

[[noreturn]] void fail(std::string_view key, std::string_view origin, const std::string& what) {
  throw config_error(std::string(key), std::string(origin), "rptdem config: " + what);
}

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

// A comment must stay on its line.
std::string one_line(std::string s) {
  std::replace_if(s.begin(), s.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return s;
}

bool valid_key_component(std::string_view c) {
  if (c.empty()) return false;
  return std::all_of(c.begin(), c.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-';
  });
}

std::vector<std::string_view> split_key(std::string_view key) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

// True if `prefix` names a table containing `key` ("a" is a table prefix of "a.b").
bool is_table_prefix(std::string_view prefix, std::string_view key) {
  return key.size() > prefix.size() && key.substr(0, prefix.size()) == prefix &&
         key[prefix.size()] == '.';
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

toml::table parse_toml(std::string_view text, std::string_view origin) {
  try {
    return toml::parse(text);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "cannot parse " << origin << " at line " << e.source().begin.line << ", column "
       << e.source().begin.column << ": " << e.description();
    fail("", origin, os.str());
  }
}

std::string read_config_file(const fs::path& file, const std::string& origin) {
  try {
    return read_text_file(file);
  } catch (const io_error&) {
    fail("", origin, "cannot read config " + origin);
  }
}

std::string file_origin(const fs::path& file) { return "file " + quote(file.string()); }

// The config file layer of a set of sources: the given file, else the built-in one.
struct file_layer {
  bool given = false;
  std::string text{};
  std::string origin{};
};

file_layer file_layer_of(const config_sources& src) {
  if (!src.file.empty()) {
    const std::string origin = file_origin(src.file);
    return {true, read_config_file(src.file, origin), origin};
  }
  if (!src.builtin.name.empty())
    return {true, std::string(src.builtin.text), "built-in file " + quote(src.builtin.name)};
  return {};
}

// A preset's description: one line of text.
std::string preset_description(const toml::node& n, std::string_view origin) {
  const auto* s = n.as_string();
  if (!s)
    fail(description_key, origin,
         "key 'description'" + from(origin) + ": expected string, got " +
             std::string(toml_type_name(n)) + " (a preset's one-line description)");
  if (s->get().find_first_of("\r\n") != std::string::npos)
    fail(description_key, origin,
         "key 'description'" + from(origin) +
             " spans several lines (a preset's one-line description)");
  return s->get();
}

// The `[preset.NAME]` tables of a parsed config file (empty if it has none); anything else
// under `preset` is an error.
const toml::table* preset_tables(const toml::table& t, std::string_view origin) {
  const toml::node* node = t.get(reserved_table);
  if (!node) return nullptr;
  const auto* presets = node->as_table();
  bool all_tables = presets != nullptr;
  if (presets)
    for (const auto& [name, p] : *presets) all_tables = all_tables && p.is_table();
  if (!all_tables)
    fail(reserved_table, origin,
         "'preset' is reserved for [preset.NAME] tables" + from(origin) +
             "; choose a preset with --preset NAME");
  return presets;
}

}  // namespace

std::string to_toml_literal(const value& v) {
  switch (type_of(v)) {
    case value_type::real: return toml_double(std::get<double>(v));
    case value_type::integer: return std::to_string(std::get<std::int64_t>(v));
    case value_type::boolean: return std::get<bool>(v) ? "true" : "false";
    case value_type::string: return toml_string_literal(std::get<std::string>(v));
    case value_type::real_array: {
      std::string s = "[";
      const auto& a = std::get<std::vector<double>>(v);
      for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + toml_double(a[i]);
      return s + "]";
    }
  }
  return "?";
}

// ---------------------------------------------------------------- checks

namespace checks {
namespace {
// Applies a numeric predicate to a double, an int, or each element of an array.
value_check numeric(std::function<bool(double)> ok, std::string requirement) {
  return [ok = std::move(ok), requirement = std::move(requirement)](const value& v) {
    auto good = [&](double d) { return std::isfinite(d) && ok(d); };
    if (const auto* d = std::get_if<double>(&v)) return good(*d) ? std::string() : requirement;
    if (const auto* i = std::get_if<std::int64_t>(&v))
      return good(static_cast<double>(*i)) ? std::string() : requirement;
    if (const auto* a = std::get_if<std::vector<double>>(&v)) {
      for (double d : *a)
        if (!good(d)) return "every element " + requirement;
    }
    return std::string();
  };
}
}  // namespace

value_check finite() {
  return numeric([](double) { return true; }, "must be finite");
}
value_check positive() {
  return numeric([](double d) { return d > 0; }, "must be > 0");
}
value_check non_negative() {
  return numeric([](double d) { return d >= 0; }, "must be >= 0");
}
value_check in_range(double lo, double hi) {
  return numeric([lo, hi](double d) { return d >= lo && d <= hi; },
                 "must lie in [" + format_double(lo) + ", " + format_double(hi) + "]");
}
value_check positive_at_most(double hi) {
  return numeric([hi](double d) { return d > 0 && d <= hi; },
                 "must lie in (0, " + format_double(hi) + "]");
}
value_check one_of(std::vector<std::string> words) {
  return [words = std::move(words)](const value& v) {
    const auto* s = std::get_if<std::string>(&v);
    if (!s || std::find(words.begin(), words.end(), *s) != words.end()) return std::string();
    std::string r = "must be one of:";
    for (const auto& w : words) r += " " + w;
    return r;
  };
}
value_check non_empty() {
  return [](const value& v) {
    if (const auto* s = std::get_if<std::string>(&v); s && s->empty()) return std::string("must not be empty");
    if (const auto* a = std::get_if<std::vector<double>>(&v); a && a->empty())
      return std::string("must not be empty");
    return std::string();
  };
}
value_check all_of(std::vector<value_check> list) {
  return [list = std::move(list)](const value& v) {
    for (const auto& c : list)
      if (std::string why = c(v); !why.empty()) return why;
    return std::string();
  };
}
}  // namespace checks

// ---------------------------------------------------------------- rules

namespace rules {
namespace {
double number(const config& c, const std::string& key) {
  const value& v = c.raw(key);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
key_rule compare(std::string lo, std::string hi, bool strict) {
  std::string why = lo + (strict ? " must be < " : " must be <= ") + hi;
  return {{lo, hi}, [lo, hi, strict, why](const config& c) {
            const double a = number(c, lo), b = number(c, hi);
            return (strict ? a < b : a <= b) ? std::string() : why;
          }};
}
}  // namespace

key_rule less(std::string lo, std::string hi) { return compare(std::move(lo), std::move(hi), true); }
key_rule at_most(std::string lo, std::string hi) {
  return compare(std::move(lo), std::move(hi), false);
}
key_rule sum_at_most(std::vector<std::string> keys, double max) {
  std::string why = "their sum must be <= " + format_double(max);
  return {keys, [keys, max, why](const config& c) {
            double sum = 0.0;
            for (const auto& k : keys) sum += number(c, k);
            return sum <= max ? std::string() : why;
          }};
}
}  // namespace rules

// ---------------------------------------------------------------- schema

schema& schema::add(key_spec spec) {
  const std::string& k = spec.key;
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("rptdem config schema: key '" + k + "' " + why);
  };
  const auto parts = split_key(k);
  if (!std::all_of(parts.begin(), parts.end(), valid_key_component))
    bad("is not a dotted path of [A-Za-z0-9_-] words");
  if (parts.front() == reserved_table) bad("uses the reserved table name 'preset'");
  if (k == description_key) bad("is reserved for a preset's one-line description");
  for (const auto& other : keys_) {
    if (other.key == k) bad("is declared twice");
    if (is_table_prefix(other.key, k) || is_table_prefix(k, other.key))
      bad("clashes with key '" + other.key + "' (a key cannot also be a table)");
  }
  if (type_of(spec.default_value) != spec.type)
    bad("has a default of the wrong type (expected " + std::string(type_name(spec.type)) + ")");
  if (spec.check) {
    const std::string why = spec.check(spec.default_value);
    if (!why.empty()) bad("has a default that fails its check: " + why);
  }
  keys_.push_back(std::move(spec));
  return *this;
}

schema& schema::real(std::string key, double def, std::string unit, std::string description,
                     value_check check) {
  return add({std::move(key), value_type::real, def, std::move(unit), std::move(description),
              std::move(check)});
}
schema& schema::integer(std::string key, std::int64_t def, std::string unit,
                        std::string description, value_check check) {
  return add({std::move(key), value_type::integer, def, std::move(unit), std::move(description),
              std::move(check)});
}
schema& schema::boolean(std::string key, bool def, std::string description) {
  return add({std::move(key), value_type::boolean, def, "", std::move(description), {}});
}
schema& schema::string(std::string key, std::string def, std::string description,
                       value_check check) {
  return add({std::move(key), value_type::string, std::move(def), "", std::move(description),
              std::move(check)});
}
schema& schema::real_array(std::string key, std::vector<double> def, std::string unit,
                           std::string description, value_check check) {
  return add({std::move(key), value_type::real_array, std::move(def), std::move(unit),
              std::move(description), std::move(check)});
}

schema& schema::rename(std::string_view old_key, std::string new_key, std::string description) {
  const auto it = std::find_if(keys_.begin(), keys_.end(),
                               [&](const key_spec& k) { return k.key == old_key; });
  if (it == keys_.end())
    throw std::invalid_argument("rptdem config schema: cannot rename undeclared key '" +
                                std::string(old_key) + "'");
  const auto at = it - keys_.begin();
  const key_spec old = *it;
  keys_.erase(it);
  key_spec spec = old;
  spec.key = new_key;
  spec.description = std::move(description);
  try {
    add(std::move(spec));  // checks the new name
  } catch (...) {
    keys_.insert(keys_.begin() + at, old);  // a failed rename leaves the schema as it was
    throw;
  }
  renamed_[std::string(old_key)] = new_key;
  return retire(std::string(old_key), std::move(new_key));
}

schema& schema::retire(std::string old_key, std::string replacement) {
  if (find(old_key))
    throw std::invalid_argument("rptdem config schema: key '" + old_key +
                                "' cannot be retired, it is declared");
  replaced_[std::move(old_key)] = std::move(replacement);
  return *this;
}

const std::string* schema::replacement(std::string_view old_key) const {
  const auto it = replaced_.find(old_key);
  return it == replaced_.end() ? nullptr : &it->second;
}

std::string_view schema::current_name(std::string_view key) const {
  const auto it = renamed_.find(key);
  return it == renamed_.end() ? key : std::string_view(it->second);
}

schema& schema::rule(key_rule r) {
  for (const auto& k : r.keys)
    if (!find(current_name(k)))
      throw std::invalid_argument("rptdem config schema: a rule reads undeclared key '" + k + "'");
  if (r.keys.empty() || !r.check)
    throw std::invalid_argument("rptdem config schema: a rule needs keys and a check");
  rules_.push_back(std::move(r));
  return *this;
}

schema& schema::add_preset(std::string name, std::string toml_text) {
  if (!valid_key_component(name))
    throw std::invalid_argument("rptdem config schema: preset name '" + name +
                                "' is not a [A-Za-z0-9_-] word");
  presets_[std::move(name)] = std::move(toml_text);
  return *this;
}

const key_spec* schema::find(std::string_view key) const {
  for (const auto& s : keys_)
    if (s.key == key) return &s;
  return nullptr;
}

std::string schema::describe() const { return describe(list_presets(*this, {})); }

std::string schema::describe(const std::vector<preset_info>& presets) const {
  std::size_t wk = 3, wt = 4, wd = 7;
  for (const auto& s : keys_) {
    wk = std::max(wk, s.key.size());
    wt = std::max(wt, type_name(s.type).size());
    wd = std::max(wd, std::min<std::size_t>(to_toml_literal(s.default_value).size(), 24));
  }
  std::ostringstream os;
  auto pad = [](std::string s, std::size_t w) {
    if (s.size() < w) s.append(w - s.size(), ' ');
    return s;
  };
  os << pad("key", wk) << "  " << pad("type", wt) << "  " << pad("default", wd)
     << "  unit  description\n";
  for (const auto& s : keys_) {
    os << pad(s.key, wk) << "  " << pad(std::string(type_name(s.type)), wt) << "  "
       << pad(to_toml_literal(s.default_value), wd) << "  " << pad(s.unit.empty() ? "" : "[" + s.unit + "]", 4)
       << "  " << s.description << "\n";
  }
  if (!presets.empty()) {
    os << "\npresets:";
    for (const auto& p : presets) os << " " << p.name;
    os << "\n";
  }
  return os.str();
}

// ---------------------------------------------------------------- config

config::config(schema s) : schema_(std::move(s)) {
  for (const auto& k : schema_.keys()) values_[k.key] = {k.default_value, "default"};
}

config config::resolve(const schema& s, const config_sources& src) {
  config c(s);
  const file_layer file = file_layer_of(src);
  if (!src.preset.empty()) c.apply_preset(src.preset, file.text, file.given ? file.origin : "");
  if (file.given) c.apply_toml(file.text, file.origin);
  for (const auto& o : src.overrides) c.apply_override(o);
  c.check_rules();
  return c;
}

std::string config::describe_value(std::string_view key) const {
  const key_spec* spec = schema_.find(schema_.current_name(key));
  const std::string unit = spec && !spec->unit.empty() ? " [" + spec->unit + "]" : "";
  return to_toml_literal(raw(key)) + unit;
}

void config::check_rules() const {
  for (const auto& r : schema_.rules()) {
    const std::string why = r.check(*this);
    if (why.empty()) continue;
    std::string keys;
    for (std::size_t i = 0; i < r.keys.size(); ++i) {
      const std::string& k = r.keys[i];
      keys += (i == 0 ? "" : i + 1 == r.keys.size() ? " and " : ", ") + quote(k) + " = " +
              describe_value(k) + from(origin(k));
    }
    fail(r.keys.front(), origin(r.keys.front()),
         std::string(r.keys.size() == 1 ? "key " : "keys ") + keys + " " +
             (r.keys.size() == 1 ? "is" : "are") + " invalid: " + why);
  }
}

std::string config_difference(const config& there, const config& here,
                              const std::vector<std::string>& ignore) {
  const std::string k = here.first_difference(there, ignore);
  if (k.empty()) return k;
  return "key " + quote(k) + " is " + there.describe_value(k) + " there and " +
         here.describe_value(k) + " here" + from(here.origin(k));
}

void check_checkpoint_config(const fs::path& file, std::string_view stored_toml,
                             const config& cfg, const std::vector<std::string>& ignore) {
  const std::string name = "rptdem checkpoint " + quote(file.string());
  config stored(cfg.keys());
  stored.apply_toml(stored_toml, name);
  if (const std::string d = config_difference(stored, cfg, ignore); !d.empty())
    throw checkpoint_error(name + " was written with another configuration: " + d +
                           "; restart with the run's own options (or --config DIR/config.toml)");
}

std::string config::first_difference(const config& other,
                                     const std::vector<std::string>& ignore) const {
  for (const auto& k : schema_.keys()) {
    const bool skipped = std::any_of(ignore.begin(), ignore.end(), [&](const std::string& p) {
      return k.key.compare(0, p.size(), p) == 0;
    });
    if (skipped) continue;
    const auto it = other.values_.find(k.key);
    if (it == other.values_.end() || !same_value(it->second.v, raw(k.key))) return k.key;
  }
  return {};
}

namespace {

// Converts a TOML node to the key's type, or explains why not.
value convert(const toml::node& n, const key_spec& spec, std::string_view origin) {
  auto wrong = [&](std::string_view got) -> value {
    fail(spec.key, origin,
         "key " + quote(spec.key) + from(origin) + ": expected " +
             std::string(type_name(spec.type)) + ", got " + std::string(got));
  };
  switch (spec.type) {
    case value_type::real:
      if (auto f = n.as_floating_point()) return f->get();
      if (auto i = n.as_integer()) return static_cast<double>(i->get());
      return wrong(toml_type_name(n));
    case value_type::integer:
      if (auto i = n.as_integer()) return static_cast<std::int64_t>(i->get());
      return wrong(toml_type_name(n));
    case value_type::boolean:
      if (auto b = n.as_boolean()) return b->get();
      return wrong(toml_type_name(n));
    case value_type::string:
      if (auto s = n.as_string()) return s->get();
      return wrong(toml_type_name(n));
    case value_type::real_array: {
      const auto* a = n.as_array();
      if (!a) return wrong(toml_type_name(n));
      std::vector<double> out;
      for (const auto& e : *a) {
        if (auto f = e.as_floating_point()) out.push_back(f->get());
        else if (auto i = e.as_integer()) out.push_back(static_cast<double>(i->get()));
        else return wrong("array containing " + std::string(toml_type_name(e)));
      }
      return out;
    }
  }
  return wrong("?");
}

}  // namespace

void config::unknown_key(std::string_view key, std::string_view origin) const {
  if (const std::string* now = schema_.replacement(key))
    fail(key, origin, "key " + quote(key) + from(origin) + " was replaced by " + quote(*now));
  std::string msg = "unknown key " + quote(key) + from(origin);
  const key_spec* best = nullptr;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& k : schema_.keys()) {
    const std::size_t d = edit_distance(k.key, key);
    if (d < best_d) best_d = d, best = &k;
  }
  if (best && best_d <= std::max<std::size_t>(2, key.size() / 4))
    msg += "; did you mean " + quote(best->key) + "?";
  fail(key, origin, msg);
}

void config::set(std::string_view key, value v, std::string_view origin) {
  const key_spec* spec = schema_.find(key);
  if (!spec) unknown_key(key, origin);
  if (type_of(v) != spec->type) {
    // Programmatic set(): same rule as TOML, an int is accepted for a double.
    if (spec->type == value_type::real && type_of(v) == value_type::integer)
      v = static_cast<double>(std::get<std::int64_t>(v));
    else
      fail(key, origin,
           "key " + quote(key) + from(origin) + ": expected " +
               std::string(type_name(spec->type)) + ", got " +
               std::string(type_name(type_of(v))));
  }
  if (spec->check) {
    const std::string why = spec->check(v);
    if (!why.empty()) {
      const std::string unit = spec->unit.empty() ? "" : " [" + spec->unit + "]";
      fail(key, origin,
           "key " + quote(key) + " = " + to_toml_literal(v) + unit + from(origin) +
               " is invalid: " + why);
    }
  }
  values_[spec->key] = {std::move(v), std::string(origin)};
}

namespace {

// Walks a TOML table depth first, calling f(dotted_key, node) for every non-table node.
template <class F>
void for_each_leaf(const toml::table& t, const std::string& prefix, bool skip_presets,
                   std::string_view origin, F&& f) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (skip_presets && prefix.empty() && k.str() == reserved_table) {
      // Only [preset.NAME] tables may live there; `preset = "x"` would be silently ignored.
      preset_tables(t, origin);
      continue;
    }
    if (const auto* sub = node.as_table()) for_each_leaf(*sub, key, false, origin, f);
    else f(key, node);
  }
}

}  // namespace

void config::apply_toml(std::string_view text, std::string_view origin) {
  const toml::table t = parse_toml(text, origin);
  for_each_leaf(t, "", true, origin, [&](const std::string& key, const toml::node& n) {
    const key_spec* spec = schema_.find(key);
    if (!spec) unknown_key(key, origin);
    set(key, convert(n, *spec, origin), origin);
  });
}

void config::apply_file(const fs::path& file) {
  const std::string origin = file_origin(file);
  apply_toml(read_config_file(file, origin), origin);
}

void config::apply_preset(std::string_view name, const fs::path& file) {
  if (file.empty()) return apply_preset(name, "", "");
  const std::string origin = file_origin(file);
  apply_preset(name, read_config_file(file, origin), origin);
}

void config::apply_preset(std::string_view name, std::string_view file_text,
                          std::string_view file_origin) {
  // The keys of a preset's table; its description configures nothing.
  const auto apply = [&](const toml::table& preset, const std::string& origin) {
    for_each_leaf(preset, "", false, origin, [&](const std::string& key, const toml::node& n) {
      if (key == description_key) {
        preset_description(n, origin);
        return;
      }
      const key_spec* spec = schema_.find(key);
      if (!spec) unknown_key(key, origin);
      set(key, convert(n, *spec, origin), origin);
    });
  };
  std::vector<std::string> known;
  if (!file_origin.empty()) {
    const toml::table t = parse_toml(file_text, file_origin);
    if (const toml::table* presets = preset_tables(t, file_origin)) {
      if (const auto* p = presets->get_as<toml::table>(name))
        return apply(*p, "preset " + quote(name) + " in " + std::string(file_origin));
      for (const auto& [n, p] : *presets) known.emplace_back(n.str());
    }
  }
  const auto it = schema_.presets().find(name);
  if (it == schema_.presets().end()) {
    for (const auto& [n, text] : schema_.presets()) known.push_back(n);
    std::sort(known.begin(), known.end());
    known.erase(std::unique(known.begin(), known.end()), known.end());
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    fail("", "preset " + quote(name),
         "unknown preset " + quote(name) +
             (file_origin.empty() ? "" : " (not in " + std::string(file_origin) + " either)") +
             "; known presets: " + (list.empty() ? "none" : list));
  }
  const std::string origin = "preset " + quote(name);
  apply(parse_toml(it->second, origin), origin);
}

std::vector<preset_info> list_presets(const schema& s, const config_sources& src) {
  std::map<std::string, preset_info, std::less<>> all;
  const auto add = [&](std::string_view name, const toml::table& t, const std::string& where,
                       const std::string& origin) {
    const toml::node* d = t.get(description_key);
    all[std::string(name)] = {std::string(name), d ? preset_description(*d, origin) : "", where};
  };
  for (const auto& [name, text] : s.presets()) {
    const std::string origin = "preset " + quote(name);
    add(name, parse_toml(text, origin), "program", origin);
  }
  const file_layer file = file_layer_of(src);
  if (file.given) {
    const toml::table t = parse_toml(file.text, file.origin);
    if (const toml::table* presets = preset_tables(t, file.origin))
      for (const auto& [name, p] : *presets)
        add(name.str(), *p.as_table(), file.origin,
            "preset " + quote(name.str()) + " in " + file.origin);
  }
  std::vector<preset_info> out;
  for (auto& [name, p] : all) out.push_back(std::move(p));
  return out;
}

std::string describe_presets(const std::vector<preset_info>& presets) {
  if (presets.empty()) return "no presets\n";
  std::size_t w = 0;
  for (const auto& p : presets) w = std::max(w, p.name.size());
  std::string out;
  for (const auto& p : presets) {
    std::string line = p.name;
    if (!p.description.empty()) line += std::string(w - p.name.size() + 2, ' ') + p.description;
    out += line + "\n";
  }
  return out;
}

void config::apply_override(std::string_view kv) {
  const std::string origin = "--set " + std::string(kv);
  const auto eq = kv.find('=');
  if (eq == std::string_view::npos) fail("", origin, "override '" + std::string(kv) + "' is not key=value");
  const std::string_view key = trim(kv.substr(0, eq));
  const std::string_view text = trim(kv.substr(eq + 1));
  if (key.empty()) fail("", origin, "override '" + std::string(kv) + "' has an empty key");
  const key_spec* spec = schema_.find(key);
  if (!spec) unknown_key(key, origin);
  if (text.find_first_of("\r\n") != std::string_view::npos)
    fail(key, origin, "value of " + quote(key) + from(origin) + " spans several lines");
  toml::table t;
  bool parsed = false;
  std::string parse_msg;
  try {
    t = toml::parse("v = " + std::string(text));
    parsed = t.size() == 1 && t.contains("v");
  } catch (const toml::parse_error& e) {
    parse_msg = std::string(e.description());
  }
  if (!parsed) {
    // Friendly path for strings: --set case.name=slate means "slate".
    if (spec->type == value_type::string) {
      set(key, std::string(text), origin);
      return;
    }
    fail(key, origin,
         "value of " + quote(key) + from(origin) + " is not a TOML value (expected " +
             std::string(type_name(spec->type)) + ")" + (parse_msg.empty() ? "" : ": " + parse_msg));
  }
  set(key, convert(*t.get("v"), *spec, origin), origin);
}

const config::entry& config::at(std::string_view key) const {
  const auto it = values_.find(schema_.current_name(key));
  if (it == values_.end()) fail(key, "program", "get(): undeclared key " + quote(key));
  return it->second;
}

const value& config::raw(std::string_view key) const { return at(key).v; }
const std::string& config::origin(std::string_view key) const { return at(key).origin; }

template <class T>
T config::get(std::string_view key) const {
  const value& v = at(key).v;
  auto mismatch = [&](std::string_view asked) -> T {
    fail(key, "program",
         "get<" + std::string(asked) + ">(" + quote(key) + "): the key is declared as " +
             std::string(type_name(type_of(v))));
  };
  if constexpr (std::is_same_v<T, int>) {
    const auto* i = std::get_if<std::int64_t>(&v);
    if (!i) return mismatch("int");
    if (*i < std::numeric_limits<int>::min() || *i > std::numeric_limits<int>::max())
      fail(key, origin(key), "key " + quote(key) + " = " + std::to_string(*i) + " does not fit in int");
    return static_cast<int>(*i);
  } else {
    const auto* p = std::get_if<T>(&v);
    if (!p) {
      if constexpr (std::is_same_v<T, double>) return mismatch("double");
      else if constexpr (std::is_same_v<T, std::int64_t>) return mismatch("int64");
      else if constexpr (std::is_same_v<T, bool>) return mismatch("bool");
      else if constexpr (std::is_same_v<T, std::string>) return mismatch("string");
      else return mismatch("vector<double>");
    }
    return *p;
  }
}

template double config::get<double>(std::string_view) const;
template std::int64_t config::get<std::int64_t>(std::string_view) const;
template int config::get<int>(std::string_view) const;
template bool config::get<bool>(std::string_view) const;
template std::string config::get<std::string>(std::string_view) const;
template std::vector<double> config::get<std::vector<double>>(std::string_view) const;

std::string config::to_toml() const {
  // Group keys by their table, tables in order of first declaration; top-level keys first
  // (TOML puts them before any [table] header).
  std::vector<std::string> tables;
  std::map<std::string, std::vector<const key_spec*>> by_table;
  for (const auto& k : schema_.keys()) {
    const auto dot = k.key.rfind('.');
    const std::string table = dot == std::string::npos ? "" : k.key.substr(0, dot);
    if (!by_table.count(table)) tables.push_back(table);
    by_table[table].push_back(&k);
  }
  std::stable_partition(tables.begin(), tables.end(), [](const std::string& t) { return t.empty(); });
  std::ostringstream os;
  os << "# rptdem resolved configuration: every key, its value and where it came from.\n"
        "# Re-run with --config this file to reproduce the run.\n";
  for (const auto& table : tables) {
    if (!table.empty()) os << "\n[" << table << "]\n";
    for (const key_spec* k : by_table[table]) {
      const entry& e = values_.at(k->key);
      const std::string leaf = table.empty() ? k->key : k->key.substr(table.size() + 1);
      os << leaf << " = " << to_toml_literal(e.v) << "  #";
      if (!k->unit.empty()) os << " [" << k->unit << "]";
      if (!k->description.empty()) os << " " << one_line(k->description);
      os << " (" << one_line(e.origin) << ")\n";
    }
  }
  return os.str();
}

}  // namespace rptdem::io
