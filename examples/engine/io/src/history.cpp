// CSV history writer and reader; one fwrite + fflush per row keeps a killed run's file valid.
#include "io/history.hpp"

#include "io/files.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace rptdem::io {

namespace fs = std::filesystem;

namespace {

void check_columns(const std::vector<std::string>& columns) {
  if (columns.empty()) throw std::invalid_argument("rptdem history: no columns");
  std::set<std::string> seen;
  for (const auto& c : columns) {
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument("rptdem history: bad column name '" + c +
                                  "' (empty, or contains , \" or a line break)");
    if (!seen.insert(c).second)
      throw std::invalid_argument("rptdem history: duplicate column name '" + c + "'");
  }
}

std::string header_line(const std::vector<std::string>& columns) {
  std::string h;
  for (std::size_t i = 0; i < columns.size(); ++i) h += (i ? "," : "") + columns[i];
  return h + "\n";
}

std::vector<std::string> split_commas(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto c = line.find(',', start);
    out.emplace_back(line.substr(start, c == std::string_view::npos ? c : c - start));
    if (c == std::string_view::npos) break;
    start = c + 1;
  }
  return out;
}

std::string_view strip_cr(std::string_view s) {
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

}  // namespace

history_writer::history_writer(const fs::path& file, std::vector<std::string> columns)
    : path_(file), columns_(std::move(columns)) {
  check_columns(columns_);
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw io_error("rptdem history: cannot create '" + file.string() + "'");
  const std::string h = header_line(columns_);
  if (std::fwrite(h.data(), 1, h.size(), f_) != h.size() || std::fflush(f_) != 0)
    throw io_error("rptdem history: cannot write '" + file.string() + "'");
}

history_writer history_writer::resume(const fs::path& file, std::vector<std::string> columns,
                                      std::size_t keep_rows) {
  check_columns(columns);
  const std::string text = read_text_file(file);
  const std::string h = header_line(columns);
  const auto first_nl = text.find('\n');
  if (first_nl == std::string::npos ||
      strip_cr(std::string_view(text).substr(0, first_nl)) != std::string_view(h).substr(0, h.size() - 1))
    throw io_error("rptdem history: '" + file.string() +
                   "' has a different header than this run's columns; cannot resume it");
  // Byte offset just after the keep_rows-th data line.
  std::size_t end = first_nl + 1;
  for (std::size_t r = 0; r < keep_rows; ++r) {
    const auto nl = text.find('\n', end);
    if (nl == std::string::npos)
      throw io_error("rptdem history: '" + file.string() + "' has " + std::to_string(r) +
                     " complete rows, fewer than the " + std::to_string(keep_rows) +
                     " the checkpoint recorded");
    end = nl + 1;
  }
  std::error_code ec;
  fs::resize_file(file, end, ec);
  if (ec) throw io_error("rptdem history: cannot truncate '" + file.string() + "': " + ec.message());
  history_writer w;
  w.path_ = file;
  w.columns_ = std::move(columns);
  w.rows_ = keep_rows;
  w.f_ = std::fopen(file.c_str(), "ab");
  if (!w.f_) throw io_error("rptdem history: cannot append to '" + file.string() + "'");
  return w;
}

history_writer::history_writer(history_writer&& o) noexcept
    : path_(std::move(o.path_)),
      columns_(std::move(o.columns_)),
      f_(std::exchange(o.f_, nullptr)),
      rows_(o.rows_),
      line_(std::move(o.line_)) {}

history_writer& history_writer::operator=(history_writer&& o) noexcept {
  if (this != &o) {
    if (f_) std::fclose(f_);
    path_ = std::move(o.path_);
    columns_ = std::move(o.columns_);
    f_ = std::exchange(o.f_, nullptr);
    rows_ = o.rows_;
    line_ = std::move(o.line_);
  }
  return *this;
}

history_writer::~history_writer() {
  if (f_) std::fclose(f_);
}

void history_writer::row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("rptdem history: row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns in '" +
                                path_.string() + "'");
  if (!f_) throw io_error("rptdem history: writer for '" + path_.string() + "' is closed");
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line_ += ',';
    line_ += format_double(values[i]);
  }
  line_ += '\n';
  if (std::fwrite(line_.data(), 1, line_.size(), f_) != line_.size() || std::fflush(f_) != 0)
    throw io_error("rptdem history: cannot write to '" + path_.string() + "'");
  ++rows_;
}

std::size_t history_table::column_index(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) {
    std::string known;
    for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
    throw io_error("rptdem history: no column '" + std::string(name) + "' (columns: " + known + ")");
  }
  return static_cast<std::size_t>(it - columns.begin());
}

std::vector<double> history_table::column(std::string_view name) const {
  const std::size_t i = column_index(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[i]);
  return out;
}

history_table read_history(const fs::path& file) {
  const std::string text = read_text_file(file);
  history_table t;
  std::string_view rest(text);
  std::size_t line_no = 0;
  bool header = true;
  while (!rest.empty()) {
    const auto nl = rest.find('\n');
    const bool complete = nl != std::string_view::npos;
    const std::string_view line = strip_cr(rest.substr(0, complete ? nl : rest.size()));
    rest.remove_prefix(complete ? nl + 1 : rest.size());
    ++line_no;
    if (header) {
      t.columns = split_commas(line);
      header = false;
      continue;
    }
    if (line.empty() && complete) continue;
    const auto cells = split_commas(line);
    std::vector<double> row(cells.size());
    bool ok = cells.size() == t.columns.size();
    for (std::size_t i = 0; ok && i < cells.size(); ++i) ok = parse_double(cells[i], row[i]);
    if (!ok) {
      if (!complete) break;  // the unfinished last write of a killed run
      throw io_error("rptdem history: '" + file.string() + "' line " + std::to_string(line_no) +
                     ": expected " + std::to_string(t.columns.size()) + " numbers");
    }
    t.rows.push_back(std::move(row));
  }
  if (header) throw io_error("rptdem history: '" + file.string() + "' is empty (no header)");
  return t;
}

std::vector<std::string> read_history_columns(const fs::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) throw io_error("rptdem history: cannot read '" + file.string() + "'");
  std::string line;
  int c;
  while ((c = std::fgetc(f)) != EOF && c != '\n') line += static_cast<char>(c);
  std::fclose(f);
  if (line.empty()) throw io_error("rptdem history: '" + file.string() + "' has no header");
  return split_commas(strip_cr(line));
}

}  // namespace rptdem::io
