// io/config.hpp: a configuration schema the host declares, and a resolved configuration
// layered from four sources, later ones winning:
//
//     schema defaults  <-  preset  <-  config file (TOML)  <-  --set key=value overrides
//
// A preset is a TOML table `[preset.NAME]` inside the config file, or a TOML text the host
// registers in the schema (the file's table wins if both exist); its `description` key is a
// one-line description (--list-presets), not a configuration key. The config file is the one
// given (--config), else the program's built-in one (builtin_file). Every key must be declared:
// an unknown key, a value of the wrong type, or a value its check rejects throws
// rptdem::io::config_error naming the key and the source it came from. See docs/engine_io.md.
//
//     rptdem::io::schema s;
//     s.real("sample.width", 0.05, "m", "specimen width", rptdem::io::checks::positive());
//     s.integer("run.seed", 1, "-", "random seed");
//     s.add_preset("quick", "sample.width = 0.02\n");
//     auto cfg = rptdem::io::config::resolve(s, {.preset = "quick", .file = "ucmct.toml",
//                                                 .overrides = {"sample.width=0.03"}});
//     double w = cfg.get<double>("sample.width");     // 0.03, origin "--set sample.width=0.03"
//     write_text_file(out / "config.toml", cfg.to_toml());
#pragma once

#include "io/errors.hpp"
#include "io/files.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rptdem::io {

/// The five value types a key can have. TOML integers are accepted where a double is
/// expected (and in arrays of double); nothing else converts implicitly.
enum class value_type { real, integer, boolean, string, real_array };

/// "double", "int", "bool", "string", "array of double": the words error messages use.
std::string_view type_name(value_type t) noexcept;

/// One value; the alternative held always matches the key's value_type.
using value = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

/// The value as TOML text, as config.toml and the error messages write it.
std::string to_toml_literal(const value& v);

/// A check on a value: returns "" when the value is acceptable, else the requirement it
/// violates ("must be > 0"), which the error message quotes.
using value_check = std::function<std::string(const value&)>;

/// Ready-made checks. Numeric checks apply to double and int keys and to every element of an
/// array of double; they also reject NaN and infinities.
namespace checks {
value_check finite();
value_check positive();                              ///< > 0
value_check non_negative();                          ///< >= 0
value_check in_range(double lo, double hi);          ///< lo <= v <= hi
value_check positive_at_most(double hi);              ///< 0 < v <= hi
value_check one_of(std::vector<std::string> words);  ///< string keys: one of the words
value_check non_empty();                             ///< strings and arrays: not empty
value_check all_of(std::vector<value_check> checks);  ///< every one of them, first failure
}  // namespace checks

class config;

/// A check over several keys whose values must agree (a lower bound below its upper bound,
/// shares that sum to at most 1, a key that another one's value requires): `check` returns ""
/// when they do, else the requirement they violate, which the error message quotes.
struct key_rule {
  std::vector<std::string> keys{};  ///< the keys it reads, named in the error
  std::function<std::string(const config&)> check{};
};

/// Ready-made rules over numeric keys (double or int).
namespace rules {
key_rule less(std::string lo, std::string hi);     ///< lo < hi
key_rule at_most(std::string lo, std::string hi);  ///< lo <= hi
key_rule sum_at_most(std::vector<std::string> keys, double max);  ///< sum of keys <= max
}  // namespace rules

/// A declared key.
struct key_spec {
  std::string key{};        ///< dotted path, e.g. "sample.width" (TOML table sample, key width)
  value_type type{};        ///< its type
  value default_value{};    ///< its default (must hold the right alternative)
  std::string unit{};       ///< SI unit, "-" for dimensionless, "" for strings and flags
  std::string description{};  ///< one line, shown by `--keys` and written into config.toml
  value_check check{};      ///< optional; empty = any value of the right type
};

/// A preset that --preset NAME can choose, as --list-presets shows it.
struct preset_info {
  std::string name{};
  std::string description{};  ///< its `description` key, one line ("" if it has none)
  /// Where it is defined: "file '...'", "built-in file '...'" or "program" (registered).
  std::string origin{};
};

/// The set of keys a host accepts, with their defaults, and the presets it registers.
/// Keys are dotted paths of letters, digits, '_' and '-'; a key may not be a prefix table of
/// another ("a" and "a.b" cannot both exist); the table name "preset" is reserved, and so is
/// the top-level name "description" (a preset's description).
/// Declaration errors are programming errors and throw std::invalid_argument.
class schema {
 public:
  schema& add(key_spec spec);
  schema& real(std::string key, double def, std::string unit, std::string description,
               value_check check = {});
  schema& integer(std::string key, std::int64_t def, std::string unit, std::string description,
                  value_check check = {});
  schema& boolean(std::string key, bool def, std::string description);
  schema& string(std::string key, std::string def, std::string description,
                 value_check check = {});
  schema& real_array(std::string key, std::vector<double> def, std::string unit,
                     std::string description, value_check check = {});

  /// Renames a declared key: a driver's own name for a key that a shared declaration made
  /// (type, default, unit and check stay; `description` replaces the old one; it moves to the
  /// end of the declaration order, beside the driver's own keys). Sources must
  /// use the new name: the old one is an error naming it (retire()); config::get of the old
  /// name reads the new key, so shared code that reads the old name serves the driver as is.
  schema& rename(std::string_view old_key, std::string new_key, std::string description);
  /// Records a key that no longer exists: a source that sets it is an error naming the key
  /// that replaced it.
  schema& retire(std::string old_key, std::string replacement);
  /// The key that replaced a retired (or renamed) key, or nullptr.
  const std::string* replacement(std::string_view old_key) const;
  /// The key a renamed key is now called; any other key as given.
  std::string_view current_name(std::string_view key) const;

  /// Declares a rule over declared keys (std::invalid_argument for an undeclared one);
  /// config::resolve checks every rule once all layers are applied.
  schema& rule(key_rule r);
  /// The declared rules, in declaration order.
  const std::vector<key_rule>& rules() const noexcept { return rules_; }

  /// Registers a preset as TOML text (same syntax as a config file, without the
  /// `[preset.NAME]` header; a `description = "..."` line describes it). The text is parsed
  /// and checked when the preset is applied.
  schema& add_preset(std::string name, std::string toml_text);

  /// The key's spec, or nullptr if undeclared.
  const key_spec* find(std::string_view key) const;
  /// Declared keys in declaration order.
  const std::vector<key_spec>& keys() const noexcept { return keys_; }
  /// Registered presets by name.
  const std::map<std::string, std::string, std::less<>>& presets() const noexcept {
    return presets_;
  }
  /// A human-readable table of all keys (key, type, default, unit, description) and the
  /// registered presets, for `--keys`.
  std::string describe() const;
  /// The same table, followed by the names of `presets` (those of a program's config file).
  std::string describe(const std::vector<preset_info>& presets) const;

 private:
  std::vector<key_spec> keys_;
  std::vector<key_rule> rules_;
  std::map<std::string, std::string, std::less<>> presets_;
  std::map<std::string, std::string, std::less<>> replaced_;  ///< old key -> its replacement
  std::map<std::string, std::string, std::less<>> renamed_;   ///< old key -> new (get())
};

/// A config file compiled into a program (CMake: rptdem_case_program; io/case_config.hpp).
struct builtin_file {
  std::string_view name{};  ///< the file's name, as origins quote it ("ucmct.toml"); "" = none
  std::string_view text{};  ///< its TOML text
};

/// Where the layers come from. Empty members are skipped.
struct config_sources {
  std::string preset{};                ///< preset name ("" = none)
  std::filesystem::path file{};        ///< TOML config file ("" = none)
  std::vector<std::string> overrides{};  ///< "key=value", value parsed as TOML (see apply_override)
  builtin_file builtin{};  ///< the program's own config file: the file layer when `file` is ""
};

/// The presets `sources` offer: the `[preset.NAME]` tables of the config file (`file`, else
/// `builtin`) and the schema's registered presets (a file's table of the same name replaces
/// the registered one), sorted by name. Throws config_error for a file that does not parse,
/// a `preset` entry that is not a table, or a description that is not one line of text.
std::vector<preset_info> list_presets(const schema& s, const config_sources& sources);
/// One line per preset, "NAME  description", the names in one column; "no presets" if none.
std::string describe_presets(const std::vector<preset_info>& presets);

/// A fully resolved configuration: every declared key has exactly one value, typed.
/// Holds its own copy of the schema.
class config {
 public:
  /// Schema defaults only (each value's origin is "default").
  explicit config(schema s);

  /// The whole precedence chain: defaults <- preset <- file <- overrides, then the schema's
  /// rules (check_rules). The file is sources.file, else sources.builtin (origin "built-in
  /// file 'NAME'"). The preset is searched first in the file's `[preset.NAME]` table, then in
  /// the schema's registered presets; an unknown preset name throws config_error listing the
  /// known ones.
  static config resolve(const schema& s, const config_sources& sources);

  /// Checks the schema's rules: the first one violated throws config_error naming every key
  /// it reads, with its value and origin, e.g. "rptdem config: keys 'short.fit_lo' = 0.6
  /// (from --set short.fit_lo=0.6) and 'short.fit_hi' = 0.5 (from default) are invalid:
  /// short.fit_lo must be < short.fit_hi".
  void check_rules() const;

  /// The first key, in declaration order, whose value differs between this configuration
  /// and `other` (same schema), skipping keys that start with one of `ignore` ("checkpoint."
  /// skips a table); "" when they agree. Values are compared, not their text or origin.
  std::string first_difference(const config& other,
                               const std::vector<std::string>& ignore = {}) const;

  /// The value of a key as TOML text with its unit, "1e-3 [m]", as error messages write it.
  std::string describe_value(std::string_view key) const;

  /// Applies the preset `name`: from `file`'s `[preset.NAME]` table if `file` is given and has
  /// it, else from the schema's registered preset.
  void apply_preset(std::string_view name, const std::filesystem::path& file = {});
  /// The same with the file given as its TOML text and its origin ("" = no file).
  void apply_preset(std::string_view name, std::string_view file_text,
                    std::string_view file_origin);
  /// Applies a TOML file's keys; its `[preset.*]` tables are skipped (they are definitions).
  void apply_file(const std::filesystem::path& file);
  /// Applies TOML text (e.g. a config.toml stored in a checkpoint); `origin` names it in errors.
  void apply_toml(std::string_view toml_text, std::string_view origin);
  /// Applies one "key=value" override. The value is parsed as a TOML value
  /// (`1e-3`, `true`, `"text"`, `[0.5, 0.6]`); for string keys an unquoted word is also
  /// accepted (`--set case.name=slate`). Key and value are trimmed of surrounding blanks.
  void apply_override(std::string_view key_equals_value);
  /// Sets one value programmatically (type-checked and checked like any other source).
  void set(std::string_view key, value v, std::string_view origin = "program");

  /// Typed getter. T is double, std::int64_t, int (range-checked), bool, std::string or
  /// std::vector<double>, and must match the key's declared type (int/int64 for integer keys);
  /// otherwise, or for an undeclared key, throws config_error.
  template <class T>
  T get(std::string_view key) const;

  /// The raw value and where it came from.
  const value& raw(std::string_view key) const;
  const std::string& origin(std::string_view key) const;

  const schema& keys() const noexcept { return schema_; }

  /// The resolved configuration as TOML, grouped in tables, each key commented with its unit,
  /// description and origin; doubles in shortest round-trip form, so reading it back
  /// (apply_toml / apply_file) reproduces every value bit for bit.
  std::string to_toml() const;

 private:
  struct entry {
    value v;
    std::string origin;
  };
  const entry& at(std::string_view key) const;
  [[noreturn]] void unknown_key(std::string_view key, std::string_view origin) const;
  schema schema_;
  std::map<std::string, entry, std::less<>> values_;
};

/// The first difference between a stored configuration (a checkpoint's, an output folder's
/// config.toml) and this run's, as a sentence: "key 'fj.emod' is 5e10 [Pa] there and
/// 5.2e10 [Pa] here (from --set fj.emod=5.2e10)"; "" when every value agrees but those of
/// the keys starting with one of `ignore`. Values are compared bit for bit, not their text.
std::string config_difference(const config& there, const config& here,
                              const std::vector<std::string>& ignore = {});

/// Compares the configuration a checkpoint stored (its config.toml text) with this run's by
/// value (config_difference, skipping `ignore`); throws checkpoint_error "rptdem checkpoint
/// 'FILE' was written with another configuration: key ..." on the first difference, and
/// config_error if the stored text does not read under cfg's schema.
void check_checkpoint_config(const std::filesystem::path& file, std::string_view stored_toml,
                             const config& cfg,
                             const std::vector<std::string>& ignore = {"checkpoint."});

extern template double config::get<double>(std::string_view) const;
extern template std::int64_t config::get<std::int64_t>(std::string_view) const;
extern template int config::get<int>(std::string_view) const;
extern template bool config::get<bool>(std::string_view) const;
extern template std::string config::get<std::string>(std::string_view) const;
extern template std::vector<double> config::get<std::vector<double>>(std::string_view) const;

}  // namespace rptdem::io
