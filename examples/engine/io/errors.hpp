// io/errors.hpp: the exception types of the engine's I/O layer. Each message names the file,
// key or column concerned, so a user can fix the input without reading the code.
#pragma once

#include <stdexcept>
#include <string>

namespace rptdem::io {

/// A file could not be read or written, or its content is malformed (CSV, VTK, PVD, plot).
/// `what()` names the file and the reason.
class io_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration problem: unknown key, wrong type, value failing the schema's check,
/// unparsable TOML or override, unknown preset. `what()` reads e.g.
/// "rptdem config: key 'sample.width' (from file 'ucmct.toml'): expected double, got string".
class config_error : public io_error {
 public:
  config_error(std::string key, std::string origin, const std::string& what)
      : io_error(what), key_(std::move(key)), origin_(std::move(origin)) {}
  /// The offending key path ("sample.width"); empty when the error is not about one key
  /// (a TOML syntax error, an unknown preset).
  const std::string& key() const noexcept { return key_; }
  /// Where the value came from: "default", "preset 'fast'", "file 'a.toml'",
  /// "--set sample.width=2".
  const std::string& origin() const noexcept { return origin_; }

 private:
  std::string key_;
  std::string origin_;
};

/// A checkpoint could not be written, or a file was rejected on reading (truncated, wrong
/// magic, foreign kind, newer version, bad checksum, payload read past its end).
/// `what()` reads "rptdem checkpoint 'run/restart.ckpt': <reason>".
class checkpoint_error : public io_error {
 public:
  using io_error::io_error;
};

}  // namespace rptdem::io
