// Versioned, checksummed binary checkpoint container with an atomic commit.
#include "io/checkpoint.hpp"

#include <bit>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace rptdem::io {

namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little,
              "checkpoints are stored little endian; add byte swapping for big-endian hosts");

namespace {

constexpr char magic[8] = {'R', 'P', 'T', 'D', 'E', 'M', 'C', 'K'};
constexpr std::size_t off_format = 8, off_version = 12, off_kind = 16, off_size = 48,
                      off_checksum = 56;
static_assert(off_kind + checkpoint_kind_max == off_size &&
              off_checksum + 8 == checkpoint_header_size);

template <class T>
void store(std::byte* at, T v) {
  std::memcpy(at, &v, sizeof v);
}
template <class T>
T load(const std::byte* at) {
  T v;
  std::memcpy(&v, at, sizeof v);
  return v;
}

[[noreturn]] void reject(const fs::path& file, const std::string& why) {
  throw checkpoint_error("rptdem checkpoint '" + file.string() + "': " + why);
}

bool valid_kind(std::string_view k) {
  if (k.empty() || k.size() > checkpoint_kind_max) return false;
  for (char c : k)
    if (c < 0x21 || c > 0x7e) return false;
  return true;
}

std::uint64_t checksum_of(const std::byte* header, const std::byte* payload, std::size_t n) {
  return fnv1a64(payload, n, fnv1a64(header, off_checksum));
}

// Reads the file and checks the container; fills header and payload.
void read_container(const fs::path& file, checkpoint_header& h, std::vector<std::byte>* payload) {
  std::ifstream in(file, std::ios::binary);
  if (!in) reject(file, "cannot open for reading");
  std::vector<std::byte> bytes;
  {
    std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) reject(file, "read error");
    bytes.resize(raw.size());
    if (!raw.empty()) std::memcpy(bytes.data(), raw.data(), raw.size());
  }
  if (bytes.empty()) reject(file, "truncated: the file is empty");
  if (bytes.size() < sizeof magic || std::memcmp(bytes.data(), magic, sizeof magic) != 0) {
    if (bytes.size() < sizeof magic && std::memcmp(bytes.data(), magic, bytes.size()) == 0)
      reject(file, "truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the header");
    reject(file, "wrong magic: not an rptdem checkpoint");
  }
  if (bytes.size() < checkpoint_header_size)
    reject(file, "truncated: " + std::to_string(bytes.size()) + " bytes, header needs " +
                     std::to_string(checkpoint_header_size));
  h.format_version = load<std::uint32_t>(bytes.data() + off_format);
  h.version = load<std::uint32_t>(bytes.data() + off_version);
  const char* k = reinterpret_cast<const char*>(bytes.data() + off_kind);
  h.kind.assign(k, ::strnlen(k, checkpoint_kind_max));
  h.payload_size = load<std::uint64_t>(bytes.data() + off_size);
  h.checksum = load<std::uint64_t>(bytes.data() + off_checksum);
  if (h.format_version == 0 || h.format_version > checkpoint_format_version)
    reject(file, "container format version " + std::to_string(h.format_version) +
                     " is not supported (this build reads up to " +
                     std::to_string(checkpoint_format_version) + ")");
  const std::uint64_t body = bytes.size() - checkpoint_header_size;
  if (body < h.payload_size)
    reject(file, "truncated: payload has " + std::to_string(body) + " of " +
                     std::to_string(h.payload_size) + " bytes");
  if (body > h.payload_size)
    reject(file, "trailing data: " + std::to_string(body - h.payload_size) +
                     " bytes after the payload");
  const std::byte* p = bytes.data() + checkpoint_header_size;
  if (checksum_of(bytes.data(), p, static_cast<std::size_t>(h.payload_size)) != h.checksum)
    reject(file, "checksum mismatch: the file is corrupt");
  if (payload) payload->assign(p, p + h.payload_size);
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) noexcept {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

checkpoint_header read_checkpoint_header(const fs::path& file) {
  checkpoint_header h;
  read_container(file, h, nullptr);
  return h;
}

checkpoint_writer::checkpoint_writer(std::string kind, std::uint32_t version)
    : kind_(std::move(kind)), version_(version) {
  if (!valid_kind(kind_))
    throw std::invalid_argument("rptdem checkpoint: kind '" + kind_ +
                                "' must be 1..32 printable ASCII characters without spaces");
}

void checkpoint_writer::put_bytes(const void* data, std::size_t n) {
  const auto* p = static_cast<const std::byte*>(data);
  payload_.insert(payload_.end(), p, p + n);
}

void checkpoint_writer::commit(const fs::path& file) const {
  std::byte header[checkpoint_header_size] = {};
  std::memcpy(header, magic, sizeof magic);
  store(header + off_format, checkpoint_format_version);
  store(header + off_version, version_);
  std::memcpy(header + off_kind, kind_.data(), kind_.size());
  store(header + off_size, static_cast<std::uint64_t>(payload_.size()));
  store(header + off_checksum, checksum_of(header, payload_.data(), payload_.size()));

  std::error_code ec;
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  fs::create_directories(dir, ec);
  fs::path tmp = file;
  tmp += ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) reject(file, "cannot create temporary '" + tmp.string() + "'");
  auto write_all = [fd](const std::byte* p, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::write(fd, p, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) return false;
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  };
  // fsync before rename: otherwise a power cut can leave the new name on empty blocks.
  const bool ok = write_all(header, sizeof header) &&
                  write_all(payload_.data(), payload_.size()) && ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (!ok || !closed) {
    fs::remove(tmp, ec);
    reject(file, "write to temporary '" + tmp.string() + "' failed");
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    reject(file, "cannot rename temporary into place: " + ec.message());
  }
  // Make the rename itself durable.
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

checkpoint_reader::checkpoint_reader(const fs::path& file, std::string_view expected_kind,
                                     std::uint32_t max_version)
    : file_(file) {
  read_container(file, header_, &payload_);
  if (header_.kind != expected_kind)
    reject(file, "kind '" + header_.kind + "' is not the expected '" + std::string(expected_kind) + "'");
  if (header_.version > max_version)
    reject(file, "version " + std::to_string(header_.version) +
                     " is newer than this program reads (up to " + std::to_string(max_version) + ")");
}

void checkpoint_reader::get_bytes(void* out, std::size_t n) {
  if (n > remaining())
    reject(file_, "payload exhausted: reading " + std::to_string(n) + " bytes at offset " +
                      std::to_string(pos_) + " of " + std::to_string(payload_.size()) +
                      " (reader and writer out of step?)");
  if (n) std::memcpy(out, payload_.data() + pos_, n);
  pos_ += n;
}

void checkpoint_reader::get(std::string& s) {
  const std::uint64_t n = get<std::uint64_t>();
  if (n > remaining()) fail_count(n, 1);
  s.resize(static_cast<std::size_t>(n));
  if (n) get_bytes(s.data(), static_cast<std::size_t>(n));
}

void checkpoint_reader::fail_count(std::uint64_t n, std::size_t elem) const {
  reject(file_, "payload exhausted: a sequence of " + std::to_string(n) + " x " +
                    std::to_string(elem) + " bytes at offset " + std::to_string(pos_) +
                    " exceeds the " + std::to_string(remaining()) + " bytes left");
}

void checkpoint_reader::expect_end() const {
  if (!at_end())
    reject(file_, std::to_string(remaining()) +
                      " unread payload bytes at the end (reader and writer out of step?)");
}

}  // namespace rptdem::io
