// creep_signature/history.hpp: reading a history CSV into the columns the checker needs.
// The CSV is the primary artefact of every case (docs/engine.md); its columns are named on the
// command line, so every lookup failure must name the column it could not find.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace rptdem::tools {

/// Bad input (unreadable file, missing column, unusable values): the CLI exits with 2.
class input_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numeric table as read: one header, columns of doubles (empty or unparsable fields are
/// NaN, so that a NaN row is dropped later, not fatal here).
struct table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< columns[c][row]
  std::size_t rows = 0;
  std::size_t malformed_rows = 0;  ///< rows whose field count differs from the header's

  /// Index of the column called `name`; throws input_error naming it and listing the
  /// available columns. `role` says what it was wanted for (e.g. "time (--time)").
  std::size_t index_of(const std::string& name, const std::string& role) const;
};

/// Comma-separated, first non-comment line is the header; lines starting with '#' and blank
/// lines are skipped; names are trimmed and may be double-quoted. `source` names the input
/// in error messages.
table read_csv(std::istream& in, const std::string& source);
table read_csv_file(const std::string& path);

/// Which columns hold what. Empty optional names mean "not given".
struct column_names {
  std::string time;                ///< required; any time unit (the name says which)
  std::string strain;              ///< required; dimensionless
  std::string stage;               ///< empty: the whole history is one stage, id 0
  std::string failure_flag;        ///< non-zero = failed
  std::string cracks;              ///< cumulative crack count N(t)
  std::string stress;              ///< stage stress (any unit)
  std::string stress_target;       ///< servo target of the stress (same unit)
  std::string unbalanced;          ///< unbalanced-force ratio R_u [-] (settled hold start)
  std::string kappa;               ///< RPT time scale kappa [-] (quasi-static part)
};

/// The history, row-aligned, after dropping rows without a usable time, strain or stage.
struct history {
  std::vector<double> time;
  std::vector<double> strain;       ///< +-inf kept: it marks divergence
  std::vector<long> stage;
  std::vector<double> failure_flag;  ///< empty when not given
  std::vector<double> cracks;        ///< empty when not given
  std::vector<double> stress;        ///< empty when not given
  std::vector<double> stress_target; ///< empty when not given
  std::vector<double> unbalanced;    ///< empty when not given
  std::vector<double> kappa;         ///< empty when not given
  std::size_t rows_read = 0;
  std::size_t rows_dropped = 0;      ///< NaN time, strain or stage
  std::size_t malformed_rows = 0;
  column_names columns;
};

/// Picks the named columns out of `t`; throws input_error for a missing column (naming it),
/// a non-integer stage value or one beyond +-1e15, or no usable row at all.
history make_history(const table& t, const column_names& names);

}  // namespace rptdem::tools
