// io/checkpoint.hpp: a versioned binary archive for checkpoint/restart.
//
// File layout (all integers little endian; the file is rejected on a big-endian host):
//
//     offset size
//          0    8  magic "RPTDEMCK"
//          8    4  u32 format version of this container (checkpoint_format_version)
//         12    4  u32 host payload version (host-chosen; the reader accepts <= its maximum)
//         16   32  kind tag: host-chosen ASCII name (e.g. "engine2d"), NUL padded
//         48    8  u64 payload length in bytes
//         56    8  u64 FNV-1a 64 checksum of bytes [0, 56) followed by the payload
//         64    n  payload: the host's put() calls, back to back, no padding
//
// put(T) writes the bytes of a padding-free T (padding_free below: numbers, enums, arrays of
// them, records proven padding free); put(vector<T>) writes a u64 element count then the
// elements; put(string) a u64 byte count then the bytes. Records with padding are written
// field by field, so that equal values always give equal files (padding bytes hold whatever
// the memory held). The reader's get() calls must mirror the writer's put() calls.
// Bit-identical restart follows because doubles are stored as their bytes.
//
//     rptdem::io::checkpoint_writer w("engine2d", 1);
//     w.put(step); w.put(t_dem); w.put(positions_flat); w.put(cfg.to_toml());
//     w.commit(out.checkpoint);                       // atomic
//     rptdem::io::checkpoint_reader r(path, "engine2d", 1);
//     auto step = r.get<std::int64_t>(); ...; r.expect_end();
#pragma once

#include "io/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <array>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace rptdem::io {

inline constexpr std::uint32_t checkpoint_format_version = 1;
inline constexpr std::size_t checkpoint_header_size = 64;
inline constexpr std::size_t checkpoint_kind_max = 32;

/// Customisation point: types whose bytes may be copied verbatim. Defaults to trivially
/// copyable non-pointer types. A host may specialise it for types it knows are safe to
/// memcpy although not formally trivially copyable (e.g. fixed-size Eigen vectors):
///     template <> struct rptdem::io::bitwise_serializable<Eigen::Vector2d> : std::true_type {};
template <class T>
struct bitwise_serializable
    : std::bool_constant<std::is_trivially_copyable_v<T> && !std::is_pointer_v<T> &&
                         !std::is_member_pointer_v<T>> {};

template <class T>
concept BitwiseSerializable = bitwise_serializable<std::remove_cv_t<T>>::value;

/// Customisation point: types whose bytes are their value, without padding, so that equal
/// values store equal bytes: numbers and enums, std::arrays of them, and types with unique
/// object representations (integer records without padding). A host declares a record of
/// plain fields padding free through no_padding, which proves it from the fields' sizes:
///     struct row { double t; std::uint64_t n; };
///     template <> struct rptdem::io::padding_free<row> : rptdem::io::no_padding<row, double, std::uint64_t> {};
/// Other records are written field by field.
template <class T>
struct padding_free : std::bool_constant<std::is_arithmetic_v<T> || std::is_enum_v<T> ||
                                         std::has_unique_object_representations_v<T>> {};
template <class T, std::size_t N>
struct padding_free<std::array<T, N>> : padding_free<T> {};

/// True when T's size is the sum of its fields' sizes (given in order) and each field is
/// padding free: then T has no padding byte.
template <class T, class... Fields>
struct no_padding : std::bool_constant<sizeof(T) == (sizeof(Fields) + ... + std::size_t{0}) &&
                                       (padding_free<Fields>::value && ...)> {};

/// What put() and get() store: bytes that are the value, and nothing else.
template <class T>
concept Storable = BitwiseSerializable<T> && padding_free<std::remove_cv_t<T>>::value;

/// FNV-1a 64-bit hash, continuing from `h` (so it can run over several buffers).
std::uint64_t fnv1a64(const void* data, std::size_t n,
                      std::uint64_t h = 0xcbf29ce484222325ull) noexcept;

/// The header of a checkpoint file, read without judging kind or version.
struct checkpoint_header {
  std::uint32_t format_version = 0;
  std::uint32_t version = 0;        ///< host payload version
  std::string kind{};
  std::uint64_t payload_size = 0;
  std::uint64_t checksum = 0;
};

/// Reads and checks the container (magic, format version, size, checksum) and returns the
/// header; for a host that accepts several kinds (e.g. "engine2d" or "engine3d").
/// Throws checkpoint_error naming the file and the reason.
checkpoint_header read_checkpoint_header(const std::filesystem::path& file);

/// Accumulates a payload in memory, then commits it to a file atomically.
class checkpoint_writer {
 public:
  /// `kind`: 1..32 printable ASCII characters; otherwise std::invalid_argument.
  checkpoint_writer(std::string kind, std::uint32_t version);

  template <Storable T>
  void put(const T& v) {
    put_bytes(&v, sizeof(T));
  }
  template <Storable T>
  void put(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) put_bytes(v.data(), v.size() * sizeof(T));
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    put_bytes(s.data(), s.size());
  }
  void put(const char* s) = delete;  // would otherwise be ambiguous: store a std::string
  void put_bytes(const void* data, std::size_t n);

  /// Writes header + payload to "<file>.tmp-<pid>", flushes it to disk, renames it over
  /// `file` and syncs the directory: a crash leaves either the previous checkpoint or the new
  /// one, never a torn file. Creates parent directories. The writer stays usable (commit
  /// again or keep putting). Throws checkpoint_error (and removes the temporary) on failure.
  void commit(const std::filesystem::path& file) const;

  const std::vector<std::byte>& payload() const noexcept { return payload_; }
  const std::string& kind() const noexcept { return kind_; }
  std::uint32_t version() const noexcept { return version_; }

 private:
  std::string kind_;
  std::uint32_t version_;
  std::vector<std::byte> payload_;
};

/// Reads a whole checkpoint and verifies it before handing out any value.
class checkpoint_reader {
 public:
  /// Rejects (checkpoint_error naming the file and the reason) a file that cannot be read,
  /// is shorter than its header or its stated payload ("truncated"), is longer ("trailing
  /// data"), has a wrong magic, a container format newer than this code, a kind other than
  /// `expected_kind`, a host version > `max_version`, or a checksum mismatch.
  checkpoint_reader(const std::filesystem::path& file, std::string_view expected_kind,
                    std::uint32_t max_version);

  template <Storable T>
  T get() {
    T v;
    get_bytes(&v, sizeof(T));
    return v;
  }
  template <Storable T>
  void get(T& v) {
    get_bytes(&v, sizeof(T));
  }
  template <Storable T>
  void get(std::vector<T>& v) {
    get_raw(v);
  }
  /// Reads a record, or a vector of records, that an older layout stored as its bytes
  /// (padding included): for migrating such files only.
  template <BitwiseSerializable T>
  void get_raw(T& v) {
    get_bytes(&v, sizeof(T));
  }
  template <BitwiseSerializable T>
  void get_raw(std::vector<T>& v) {
    const std::uint64_t n = count(sizeof(T));
    v.resize(static_cast<std::size_t>(n));
    if (n != 0) get_bytes(v.data(), static_cast<std::size_t>(n) * sizeof(T));
  }
  /// Reads a u64 element count of a sequence of `elem`-byte elements; checkpoint_error if
  /// the bytes left cannot hold them (no huge allocation from a corrupt count).
  std::uint64_t count(std::size_t elem) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > remaining() / (elem == 0 ? 1 : elem)) fail_count(n, elem);
    return n;
  }
  template <Storable T>
  std::vector<T> get_vector() {
    std::vector<T> v;
    get(v);
    return v;
  }
  void get(std::string& s);
  std::string get_string() {
    std::string s;
    get(s);
    return s;
  }
  /// Copies the next n payload bytes; checkpoint_error if fewer remain.
  void get_bytes(void* out, std::size_t n);

  std::uint32_t version() const noexcept { return header_.version; }  ///< host version found
  const std::string& kind() const noexcept { return header_.kind; }
  std::size_t remaining() const noexcept { return payload_.size() - pos_; }
  bool at_end() const noexcept { return pos_ == payload_.size(); }
  /// checkpoint_error if unread payload bytes remain (reader and writer out of step).
  void expect_end() const;
  const std::filesystem::path& path() const noexcept { return file_; }

 private:
  [[noreturn]] void fail_count(std::uint64_t n, std::size_t elem) const;
  std::filesystem::path file_;
  checkpoint_header header_;
  std::vector<std::byte> payload_;
  std::size_t pos_ = 0;
};

}  // namespace rptdem::io
