// io/files.hpp: small file and number-formatting helpers shared by the writers.
#pragma once

#include "io/errors.hpp"

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

namespace rptdem::io {

/// Writes `text` to `file` atomically: a temporary file in the same directory is written,
/// flushed to disk and renamed over `file`, so a reader (or a killed run) sees either the old
/// or the new content, never half of it. Creates parent directories. Throws io_error.
/// Used for config.toml, summary.json and .pvd files.
void write_text_file(const std::filesystem::path& file, std::string_view text);

/// The whole content of a file. Throws io_error naming the file if it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

/// `s` with every character of `table` replaced by its escape, and every other character
/// for which `other` (if given) returns a non-empty text replaced by that (the TOML and XML
/// writers' escaping).
std::string escape_chars(std::string_view s,
                         std::initializer_list<std::pair<char, std::string_view>> table,
                         std::string (*other)(unsigned char) = nullptr);

/// The shortest text that reads back to the same double ("0.1", "1e-30", "inf", "-inf",
/// "nan"); integral values below 2^53 in magnitude print without exponent ("1000000").
std::string format_double(double v);

/// Parses a whole string as a double ("nan", "inf", "-inf" accepted); false on any junk.
bool parse_double(std::string_view text, double& out) noexcept;

}  // namespace rptdem::io
