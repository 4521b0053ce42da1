// Atomic text writes and exact double formatting shared by the writers.
#include "io/files.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace rptdem::io {

namespace fs = std::filesystem;

void write_text_file(const fs::path& file, std::string_view text) {
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  // Same directory as the target, so the rename cannot cross file systems.
  fs::path tmp = file;
  tmp += ".tmp-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw io_error("rptdem: cannot write '" + file.string() + "'");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                  std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    fs::remove(tmp, ec);
    throw io_error("rptdem: error writing '" + file.string() + "'");
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw io_error("rptdem: cannot replace '" + file.string() + "': " + ec.message());
  }
}

std::string read_text_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw io_error("rptdem: cannot read '" + file.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw io_error("rptdem: error reading '" + file.string() + "'");
  return ss.str();
}

std::string escape_chars(std::string_view s,
                         std::initializer_list<std::pair<char, std::string_view>> table,
                         std::string (*other)(unsigned char)) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    const auto* hit = std::find_if(table.begin(), table.end(),
                                   [c](const auto& e) { return e.first == c; });
    if (hit != table.end()) {
      out += hit->second;
      continue;
    }
    const std::string o = other ? other(static_cast<unsigned char>(c)) : std::string();
    if (o.empty()) out += c;
    else out += o;
  }
  return out;
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  // Step counts and other integers read better without an exponent; 2^53 keeps them exact.
  const bool integral = v == std::trunc(v) && std::fabs(v) < 9007199254740992.0;
  auto r = integral ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                    : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

bool parse_double(std::string_view text, double& out) noexcept {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') {  // from_chars rejects a leading '+'; accept one, not "+-"
    ++first;
    if (first == last || *first == '-') return false;
  }
  auto r = std::from_chars(first, last, out);
  return r.ec == std::errc() && r.ptr == last;
}

}  // namespace rptdem::io
