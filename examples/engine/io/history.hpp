// io/history.hpp: the CSV history, the primary result of a run (theory §5.5: recorded at
// least every N_rec cycles and at stage boundaries).
//
// Format: one header line of column names, then one line per record, comma separated, no
// quoting, '\n' line ends. Column names carry their units (`t_dem_s`, `axial_stress_Pa`,
// `axial_strain`, `broken_bonds`). Values are written in shortest round-trip form, so the
// reader recovers every double bit for bit. Each row is written with one call and flushed,
// so a run killed at any moment leaves a valid file (at worst the last line is incomplete,
// and the reader drops it).
//
//     rptdem::io::history_writer h(out.history_csv, {"step", "t_dem_s", "axial_stress_Pa"});
//     h.row({double(step), t, sigma});
#pragma once

#include "io/errors.hpp"

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rptdem::io {

/// Appends rows of doubles to a CSV file with a fixed list of columns.
class history_writer {
 public:
  /// Creates (truncates) `file`, creating parent directories, and writes the header.
  /// Column names must be non-empty, unique and free of ',', '"', '\r' and '\n';
  /// otherwise std::invalid_argument. A file that cannot be opened throws io_error.
  history_writer(const std::filesystem::path& file, std::vector<std::string> columns);

  /// Resumes an existing history after a restart: checks that its header equals `columns`
  /// (io_error naming the file otherwise), keeps its first `keep_rows` data rows (those
  /// written before the checkpoint; the rest were written after it and will be written
  /// again) and appends after them. io_error if the file has fewer than `keep_rows` rows.
  static history_writer resume(const std::filesystem::path& file,
                               std::vector<std::string> columns, std::size_t keep_rows);

  history_writer(history_writer&& other) noexcept;
  history_writer& operator=(history_writer&& other) noexcept;
  history_writer(const history_writer&) = delete;
  history_writer& operator=(const history_writer&) = delete;
  ~history_writer();

  /// Writes one row and flushes it. `values.size()` must equal the number of columns
  /// (std::invalid_argument otherwise). NaN and infinities are written as nan, inf, -inf.
  void row(std::span<const double> values);
  void row(std::initializer_list<double> values) {
    row(std::span<const double>(values.begin(), values.size()));
  }

  const std::vector<std::string>& columns() const noexcept { return columns_; }
  /// Data rows in the file (including rows kept by resume()); store it in a checkpoint.
  std::size_t rows_written() const noexcept { return rows_; }
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  history_writer() = default;
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::FILE* f_ = nullptr;
  std::size_t rows_ = 0;
  std::string line_;  // reused buffer: one fwrite per row
};

/// A CSV history read back: column names and row-major values.
struct history_table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  /// Index of a column; io_error naming the column (and the available ones) if absent.
  std::size_t column_index(std::string_view name) const;
  /// A whole column as a vector.
  std::vector<double> column(std::string_view name) const;
};

/// Reads a CSV written by history_writer (or any numeric CSV with a header line).
/// A final line without '\n' that does not parse is dropped (a killed run's last write);
/// any other malformed line throws io_error naming the file and the line number.
history_table read_history(const std::filesystem::path& file);

/// Only the header line's column names (cheap; used by the plotter). io_error if unreadable.
std::vector<std::string> read_history_columns(const std::filesystem::path& file);

}  // namespace rptdem::io
