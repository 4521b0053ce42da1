// Determinism (docs/engine.md): 1 and 2 threads give bit-identical trajectories, and a run
// checkpointed, killed and restarted reproduces the uninterrupted run bit for bit.
#include <doctest/doctest.h>

#include "bonded_sample.hpp"
#include "engine/checkpoint.hpp"

#if defined(RPTDEM_ENGINE_HAVE_IO)
#include "io/checkpoint.hpp"
#endif

#include <omp.h>

#include <cmath>
#include <cstring>
#include <filesystem>

using namespace rptdem;
using test::bonded_sample;
using test::hyb2;
using test::loading;

namespace {
// Everything a history would record, per step, as raw doubles.
void record(const hyb2& s, const engine::box<2>& b, std::vector<double>& h) {
  h.push_back(s.t_mech());
  h.push_back(b.stress(s, 3));
  h.push_back(b.stress(s, 0));
  h.push_back(s.kinetic_energy());
  h.push_back(s.energy().creep);
  h.push_back(static_cast<double>(s.broken_bonds()));
}
void final_state(const hyb2& s, std::vector<double>& h) {
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    h.push_back(s.P.x[i].x());
    h.push_back(s.P.x[i].y());
    h.push_back(s.P.w[i]);
  }
}
bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
}  // namespace

TEST_CASE("1 and 2 threads give bit-identical histories") {
  engine::box<2> b;
  const hyb2& base = bonded_sample(b);
  const auto saved = engine::omp_min_items;
  engine::omp_min_items = 1;  // exercise the threaded paths on this small sample
  engine::adapt_threads = false;  // on 2 threads, however slow they are on a loaded machine
  std::vector<double> h1, h2;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    hyb2 s = base;
    auto pr = loading(b, 3000);
    auto& h = threads == 1 ? h1 : h2;
    while (!pr.done()) {
      pr.advance(s);
      record(s, b, h);
    }
    final_state(s, h);
    if (threads == 2) MESSAGE("cracks " << s.cracks_tension() << " tension, " << s.cracks_shear() << " shear");
  }
  engine::omp_min_items = saved;
  engine::adapt_threads = true;
  omp_set_num_threads(1);
  REQUIRE(h1.size() > 3000);
  CHECK(bit_identical(h1, h2));
}

#if defined(RPTDEM_ENGINE_HAVE_IO)
TEST_CASE("a killed-and-restarted run matches the uninterrupted one bit for bit") {
  engine::box<2> b;
  const hyb2& base = bonded_sample(b);
  const auto file = std::filesystem::temp_directory_path() / "rptdem_engine_restart_test.ckpt";
  const std::uint64_t total = 2000, at = 1100;
  std::vector<double> full, resumed;
  {
    hyb2 s = base;
    auto pr = loading(b, total);
    while (!pr.done()) {
      pr.advance(s);
      record(s, b, full);
    }
    final_state(s, full);
  }
  {
    hyb2 s = base;
    auto pr = loading(b, total);
    for (std::uint64_t k = 0; k < at; ++k) {
      pr.advance(s);
      record(s, b, resumed);
    }
    io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
    engine::save(s, w);
    engine::save(pr, w);
    w.commit(file);
  }  // the first process "dies" here
  {
    hyb2 s = base;  // a fresh process: same configuration, then the checkpoint
    auto pr = loading(b, total);
    io::checkpoint_reader r(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
    engine::load(s, r);
    engine::load(pr, r);
    r.expect_end();
    while (!pr.done()) {
      pr.advance(s);
      record(s, b, resumed);
    }
    final_state(s, resumed);
  }
  CHECK(bit_identical(full, resumed));
  // A checkpoint of another kind (3D, or another law set) is rejected with a clear error.
  CHECK_THROWS_AS(io::checkpoint_reader(file, "rptdem-engine3d-laws2", engine::checkpoint_version),
                  io::checkpoint_error);
  // A truncated file is rejected.
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  CHECK_THROWS_AS(io::checkpoint_reader(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version),
                  io::checkpoint_error);
  std::filesystem::remove(file);
}
#endif
