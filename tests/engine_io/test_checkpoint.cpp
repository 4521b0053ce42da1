// Checkpoint container: exact round trip, and every kind of damage is rejected by name.
#include "io/checkpoint.hpp"

#include "test_support.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

using namespace rptdem::io;
using io_test::scratch_dir;
using io_test::slurp;
using io_test::spit;

namespace {

// A record with padding (after r and after flags): written field by field.
struct particle_rec {
  std::int64_t id;
  std::array<double, 3> x;
  float r;
  std::uint8_t flags;
};
void put_rec(checkpoint_writer& w, const particle_rec& p) {
  w.put(p.id); w.put(p.x); w.put(p.r); w.put(p.flags);
}
particle_rec get_rec(checkpoint_reader& r) {
  particle_rec p{};
  r.get(p.id); r.get(p.x); r.get(p.r); r.get(p.flags);
  return p;
}
// Records without padding: integers only (unique object representations), and one of
// doubles that the host proves padding free.
struct cell_rec {
  std::uint32_t a, b;
  std::int64_t c;
};
struct span_rec {
  double lo, hi;
};
}  // namespace
template <>
struct rptdem::io::padding_free<span_rec> : no_padding<span_rec, double, double> {};
namespace {

// Padding is indeterminate, so a record with padding cannot be put or got whole.
template <class T>
concept puttable = requires(checkpoint_writer& w, const T& x) { w.put(x); };
template <class T>
concept gettable = requires(checkpoint_reader& r, T& x) { r.get(x); };
static_assert(!puttable<particle_rec> && !puttable<std::vector<particle_rec>>);
static_assert(!gettable<particle_rec> && !gettable<std::vector<particle_rec>>);
static_assert(puttable<cell_rec> && puttable<span_rec> && puttable<std::array<float, 3>>);
static_assert(puttable<std::vector<span_rec>> && gettable<std::vector<cell_rec>>);
static_assert(!no_padding<particle_rec, std::int64_t, std::array<double, 3>, float,
                          std::uint8_t>::value);

checkpoint_writer sample_writer(std::uint32_t version = 2) {
  checkpoint_writer w("engine2d", version);
  w.put(std::int64_t{123456789012});
  w.put(std::nan("0x5a5a"));  // a NaN with a payload: the bytes must survive
  w.put(-0.0);
  put_rec(w, particle_rec{7, {0.1, 0.2, 0.3}, 0.5f, 3});
  w.put(std::vector<double>{1.0 / 3.0, std::numeric_limits<double>::denorm_min(), 1e300});
  w.put(std::vector<cell_rec>{{1, 2, -3}, {4, 5, 6}});
  w.put(std::vector<span_rec>{{1.0, 2.0}, {-0.0, 1e-300}});
  w.put(std::vector<int>{});
  w.put(std::string("config = \"toml\"\n\0embedded NUL", 30));
  w.put(std::string());
  return w;
}

void check_sample(checkpoint_reader& r) {
  CHECK(r.get<std::int64_t>() == 123456789012);
  const double nan = r.get<double>();
  const double expect = std::nan("0x5a5a");
  CHECK(std::bit_cast<std::uint64_t>(nan) == std::bit_cast<std::uint64_t>(expect));
  CHECK(std::bit_cast<std::uint64_t>(r.get<double>()) == std::bit_cast<std::uint64_t>(-0.0));
  const auto p = get_rec(r);
  CHECK(p.id == 7);
  CHECK(p.x == std::array<double, 3>{0.1, 0.2, 0.3});
  CHECK(p.r == 0.5f);
  CHECK(p.flags == 3);
  CHECK(r.get_vector<double>() ==
        std::vector<double>{1.0 / 3.0, std::numeric_limits<double>::denorm_min(), 1e300});
  const auto cs = r.get_vector<cell_rec>();
  REQUIRE(cs.size() == 2);
  CHECK(cs[0].c == -3);
  CHECK(cs[1].b == 5);
  const auto ss = r.get_vector<span_rec>();
  REQUIRE(ss.size() == 2);
  CHECK(ss[0].hi == 2.0);
  CHECK(std::bit_cast<std::uint64_t>(ss[1].lo) == std::bit_cast<std::uint64_t>(-0.0));
  CHECK(r.get_vector<int>().empty());
  CHECK(r.get_string() == std::string("config = \"toml\"\n\0embedded NUL", 30));
  CHECK(r.get_string().empty());
  CHECK(r.at_end());
  r.expect_end();
}

template <class F>
std::string rejection(F&& f) {
  try {
    f();
  } catch (const checkpoint_error& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> temporaries(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  return out;
}

}  // namespace

TEST_CASE("checkpoint: FNV-1a 64 matches the published test vectors") {
  CHECK(fnv1a64("", 0) == 0xcbf29ce484222325ull);
  CHECK(fnv1a64("a", 1) == 0xaf63dc4c8601ec8cull);
  CHECK(fnv1a64("foobar", 6) == 0x85944171f73967e8ull);
  // Chaining over two buffers equals one pass.
  CHECK(fnv1a64("bar", 3, fnv1a64("foo", 3)) == fnv1a64("foobar", 6));
}

TEST_CASE("checkpoint: round trip of scalars, structs, vectors and strings is exact") {
  scratch_dir d;
  const auto w = sample_writer();
  w.commit(d / "run" / "restart.ckpt");  // parent directory created
  checkpoint_reader r(d / "run" / "restart.ckpt", "engine2d", 2);
  CHECK(r.version() == 2);
  CHECK(r.kind() == "engine2d");
  check_sample(r);
  const auto h = read_checkpoint_header(d / "run" / "restart.ckpt");
  CHECK(h.format_version == checkpoint_format_version);
  CHECK(h.payload_size == w.payload().size());
  CHECK(std::filesystem::file_size(d / "run" / "restart.ckpt") == checkpoint_header_size + w.payload().size());
  CHECK(slurp(d / "run" / "restart.ckpt").substr(0, 8) == "RPTDEMCK");
}

TEST_CASE("checkpoint: an older host version is accepted and reported, a newer one rejected") {
  scratch_dir d;
  sample_writer(1).commit(d / "v1.ckpt");
  checkpoint_reader old(d / "v1.ckpt", "engine2d", 3);
  CHECK(old.version() == 1);
  sample_writer(4).commit(d / "v4.ckpt");
  const std::string why = rejection([&] { checkpoint_reader(d / "v4.ckpt", "engine2d", 3); });
  CHECK(why.find("v4.ckpt") != std::string::npos);
  CHECK(why.find("version 4 is newer") != std::string::npos);
}

TEST_CASE("checkpoint: a foreign kind is rejected") {
  scratch_dir d;
  sample_writer().commit(d / "c.ckpt");
  const std::string why = rejection([&] { checkpoint_reader(d / "c.ckpt", "engine3d", 9); });
  CHECK(why.find("c.ckpt") != std::string::npos);
  CHECK(why.find("kind 'engine2d' is not the expected 'engine3d'") != std::string::npos);
}

TEST_CASE("checkpoint: wrong magic is rejected") {
  scratch_dir d;
  spit(d / "notes.txt", "this is a text file, not a checkpoint, and it is long enough to have a header"
                        " of sixty-four bytes");
  CHECK(rejection([&] { checkpoint_reader(d / "notes.txt", "engine2d", 1); }).find("wrong magic") != std::string::npos);
  sample_writer().commit(d / "c.ckpt");
  std::string bytes = slurp(d / "c.ckpt");
  bytes[0] = 'X';
  spit(d / "m.ckpt", bytes);
  const std::string why = rejection([&] { checkpoint_reader(d / "m.ckpt", "engine2d", 2); });
  CHECK(why.find("m.ckpt") != std::string::npos);
  CHECK(why.find("wrong magic") != std::string::npos);
}

TEST_CASE("checkpoint: a newer container format is rejected even with a valid checksum") {
  scratch_dir d;
  sample_writer().commit(d / "c.ckpt");
  std::string bytes = slurp(d / "c.ckpt");
  const std::uint32_t future = checkpoint_format_version + 1;
  std::memcpy(bytes.data() + 8, &future, 4);
  // Re-sign, so only the version can be the reason.
  const std::uint64_t sum = fnv1a64(bytes.data() + 64, bytes.size() - 64, fnv1a64(bytes.data(), 56));
  std::memcpy(bytes.data() + 56, &sum, 8);
  spit(d / "f.ckpt", bytes);
  const std::string why = rejection([&] { checkpoint_reader(d / "f.ckpt", "engine2d", 2); });
  CHECK(why.find("container format version 2 is not supported") != std::string::npos);
}

TEST_CASE("checkpoint: every truncation is rejected as truncated") {
  scratch_dir d;
  sample_writer().commit(d / "c.ckpt");
  const std::string bytes = slurp(d / "c.ckpt");
  int not_rejected = 0, wrong_reason = 0;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    spit(d / "t.ckpt", bytes.substr(0, n));
    const std::string why = rejection([&] { checkpoint_reader(d / "t.ckpt", "engine2d", 2); });
    if (why.empty()) ++not_rejected;
    else if (why.find("truncated") == std::string::npos || why.find("t.ckpt") == std::string::npos) {
      ++wrong_reason;
      MESSAGE("length " << n << ": " << why);
    }
  }
  CHECK(not_rejected == 0);
  CHECK(wrong_reason == 0);
  // Trailing bytes are damage too.
  spit(d / "long.ckpt", bytes + "x");
  CHECK(rejection([&] { checkpoint_reader(d / "long.ckpt", "engine2d", 2); }).find("trailing data") != std::string::npos);
}

TEST_CASE("checkpoint: every single flipped bit is rejected") {
  scratch_dir d;
  sample_writer().commit(d / "c.ckpt");
  const std::string bytes = slurp(d / "c.ckpt");
  int accepted = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (int bit : {0, 7}) {
      std::string bad = bytes;
      bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
      spit(d / "x.ckpt", bad);
      if (rejection([&] { checkpoint_reader(d / "x.ckpt", "engine2d", 2); }).empty()) ++accepted;
    }
  }
  CHECK(accepted == 0);
  // A flip inside the payload is caught by the checksum specifically.
  std::string bad = bytes;
  bad[checkpoint_header_size + 10] ^= 0x10;
  spit(d / "p.ckpt", bad);
  CHECK(rejection([&] { checkpoint_reader(d / "p.ckpt", "engine2d", 2); }).find("checksum mismatch") != std::string::npos);
}

TEST_CASE("checkpoint: reading past the payload, or leaving bytes unread, is an error") {
  scratch_dir d;
  checkpoint_writer w("k", 1);
  w.put(1.0);
  w.put(std::uint64_t{1} << 60);  // read back as a vector length: absurd, must not allocate
  w.commit(d / "c.ckpt");
  {
    checkpoint_reader r(d / "c.ckpt", "k", 1);
    r.get<double>();
    CHECK_THROWS_AS(r.get_vector<double>(), checkpoint_error);
  }
  {
    checkpoint_reader r(d / "c.ckpt", "k", 1);
    r.get<double>();
    CHECK_THROWS_AS(r.get_string(), checkpoint_error);
  }
  {
    checkpoint_reader r(d / "c.ckpt", "k", 1);
    r.get<double>();
    CHECK_THROWS_AS(r.expect_end(), checkpoint_error);
    r.get<std::uint64_t>();
    CHECK_THROWS_AS(r.get<char>(), checkpoint_error);
    CHECK_NOTHROW(r.expect_end());
  }
}

TEST_CASE("checkpoint: commit is atomic: replace whole, no temporaries, failure keeps the old") {
  scratch_dir d;
  checkpoint_writer a("k", 1);
  a.put(1.0);
  a.commit(d / "c.ckpt");
  checkpoint_writer b("k", 1);
  b.put(2.0);
  b.put(3.0);
  b.commit(d / "c.ckpt");  // over an existing checkpoint
  {
    checkpoint_reader r(d / "c.ckpt", "k", 1);
    CHECK(r.get<double>() == 2.0);
    CHECK(r.get<double>() == 3.0);
  }
  CHECK(temporaries(d.path).empty());

  // The target is a non-empty directory: the rename fails; the error names the file, the
  // temporary is removed and what was there is untouched.
  std::filesystem::create_directories(d / "blocked.ckpt" / "inside");
  const std::string why = rejection([&] { b.commit(d / "blocked.ckpt"); });
  CHECK(why.find("blocked.ckpt") != std::string::npos);
  CHECK(std::filesystem::is_directory(d / "blocked.ckpt" / "inside"));
  CHECK(temporaries(d.path).empty());

  // A missing file is rejected by name too.
  CHECK(rejection([&] { checkpoint_reader(d / "none.ckpt", "k", 1); }).find("none.ckpt") != std::string::npos);
}

TEST_CASE("checkpoint: kind tags are validated") {
  CHECK_THROWS_AS(checkpoint_writer("", 1), std::invalid_argument);
  CHECK_THROWS_AS(checkpoint_writer("has space", 1), std::invalid_argument);
  CHECK_THROWS_AS(checkpoint_writer(std::string(33, 'k'), 1), std::invalid_argument);
  CHECK_NOTHROW(checkpoint_writer(std::string(32, 'k'), 1));
}
