// Checkpoint bytes (engine/checkpoint.hpp): equal states give byte-identical files whatever
// their records' padding bytes hold; load(save(x)) restores x field by field; the layout of
// version 4 (records as their bytes) still loads.
#include <doctest/doctest.h>

#if defined(RPTDEM_ENGINE_HAVE_IO)
#include "bonded_sample.hpp"
#include "engine/checkpoint.hpp"
#include "io/checkpoint.hpp"
#include "legacy_saver.hpp"

#include <omp.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

using namespace rptdem;
using test::hyb2;

namespace {

// The bonded sample `steps` into a 3000-step compression: by 1500 steps bonds have broken,
// so every kind of record is present.
struct loaded_sample {
  hyb2 s;
  engine::protocol<hyb2> pr;
};
loaded_sample loaded(std::uint64_t steps) {
  engine::box<2> b;
  loaded_sample x{test::bonded_sample(b), test::loading(b, 3000)};
  for (std::uint64_t k = 0; k < steps; ++k) x.pr.advance(x.s);
  return x;
}

// The fields of a record, out of it and back into it, through its field list.
struct field_bytes {
  std::vector<unsigned char> buf;
  std::size_t at = 0;
  bool in = false;
  template <class U>
  void operator()(U& f) {
    if (in) {
      std::memcpy(static_cast<void*>(&f), buf.data() + at, sizeof f);
      at += sizeof f;
    } else {
      const auto* p = reinterpret_cast<const unsigned char*>(&f);
      buf.insert(buf.end(), p, p + sizeof f);
    }
  }
};
// Fills a record's memory with `garbage`, then writes its fields back: same value, other
// padding bytes.
template <class T>
void scramble(T& x, unsigned char garbage) {
  field_bytes fb;
  T::fields(x, fb);
  std::memset(static_cast<void*>(&x), garbage, sizeof x);
  fb.in = true;
  T::fields(x, fb);
}
// The same for a law state, through the law's own field list, in place.
template <class Law>
void scramble_state(typename Law::state& x, unsigned char garbage) {
  std::array<double, host_traits<Law>::doubles> d{};
  host_traits<Law>::pack(x, d.data());
  std::memset(static_cast<void*>(&x), garbage, sizeof x);
  raw::reader r{d.data()};
  if constexpr (std::is_same_v<Law, linear_model<2>>) linear_state_fields<2>::fields(x, r);
  else flat_joint_state_fields::fields(x, r);
}
// A field-list adapter (simulation::fields) that scrambles every record of a simulation.
struct scrambler {
  unsigned char garbage;
  template <class T>
  void operator()(T&) {}
  template <class T>
  void vecs(std::vector<T>&) {}
  void flag(bool&) {}
  void count(std::size_t, const char*) {}
  template <class S>
  void kappa(S&) {}
  template <class T>
  void record(T& x) { scramble(x, garbage); }
  template <class T>
  void records(std::vector<T>& v) {
    for (auto& x : v) scramble(x, garbage);
  }
  template <class Law>
  void states(std::vector<typename Law::state>& v) {
    for (auto& x : v) scramble_state<Law>(x, garbage);
  }
};

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void commit(const loaded_sample& x, const std::filesystem::path& f) {
  io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
  engine::save(x.s, w);
  engine::save(x.pr, w);
  w.commit(f);
}
void restore(loaded_sample& x, const std::filesystem::path& f) {
  io::checkpoint_reader r(f, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
  engine::load(x.s, r);
  engine::load(x.pr, r);
  r.expect_end();
}

// Everything a host can read of a simulation, each value's bytes in turn (not through the
// checkpoint's field lists, so that a field they miss shows).
struct observed {
  std::vector<unsigned char> bytes;
  template <class T>
  void add(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof v);
  }
  template <class V>
  void each(const V& v) {
    for (const auto& e : v) add(e);
  }
};
std::vector<unsigned char> observe(const hyb2& s) {
  observed o;
  const auto& P = s.P;
  o.each(P.x); o.each(P.v); o.each(P.w); o.each(P.f); o.each(P.m); o.each(P.acc);
  o.each(P.wacc); o.each(P.f_ext); o.each(P.r); o.each(P.mass); o.each(P.inertia);
  o.each(P.id); o.each(P.flags); o.each(P.damage);
  o.add(s.step_count()); o.add(s.t_mech()); o.add(s.t_rpt()); o.add(s.dt()); o.add(s.kappa());
  o.add(s.skin());
  for (std::size_t c = 0; c < s.contacts().size(); ++c) {
    const auto& k = s.contacts()[c];
    o.add(k.i); o.add(k.j); o.add(k.h.model); o.add(k.h.index); o.add(k.image); o.add(k.active);
    o.add(k.keep);
    o.add(s.contact_force(c));
  }
  hyb2::model::for_each_law([&](auto I) {
    constexpr std::size_t L = decltype(I)::value;
    using law = typename hyb2::model::template law<L>;
    std::array<double, host_traits<law>::doubles> d{};
    for (const auto& st : s.states<L>()) {
      host_traits<law>::pack(st, d.data());
      o.add(d);
    }
  });
  for (std::size_t c = 0; c < s.wall_contacts().size(); ++c) {
    const auto& k = s.wall_contacts()[c];
    o.add(k.ball); o.add(k.wall); o.add(k.active);
    o.add(s.wall_contact_force(c));
  }
  for (const auto& e : s.cracks()) {
    o.add(e.t_mech); o.add(e.t_rpt); o.add(e.position); o.add(e.id1); o.add(e.id2);
    o.add(e.mode); o.add(e.count);
  }
  o.add(s.cracks_tension()); o.add(s.cracks_shear()); o.add(s.active_contacts());
  o.add(s.energy().strain); o.add(s.energy().slip); o.add(s.energy().creep);
  o.add(s.energy().dashpot);
  for (const auto& w : s.walls()) o.add(w.origin);
  for (const auto& g : s.groups()) {
    o.add(g.velocity); o.add(g.displacement); o.add(g.force); o.add(g.stiffness); o.add(g.contacts);
    for (const auto& a : g.axis) {
      o.add(a.mode); o.add(a.velocity); o.add(a.target); o.add(a.area); o.add(a.sign);
      o.add(a.gain_factor); o.add(a.v_max);
    }
  }
  return o.bytes;
}

}  // namespace

TEST_CASE("checkpoint: equal states give byte-identical files whatever their padding holds") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto fa = dir / "rptdem_ckpt_bytes_a.ckpt", fb = dir / "rptdem_ckpt_bytes_b.ckpt";
  loaded_sample a = loaded(1500);
  loaded_sample b = a;
  REQUIRE(a.s.cracks().size() > 0);
  REQUIRE(a.s.wall_contacts().size() > 0);
  scrambler to_a{0x5a}, to_b{0xa5};
  engine::detail::state_fields(a.s, to_a);
  engine::detail::state_fields(b.s, to_b);
  // The values are equal and the memory is not: a file of the records' bytes would differ.
  CHECK(observe(a.s) == observe(b.s));
  const auto& ka = a.s.contacts();
  const auto& kb = b.s.contacts();
  CHECK(std::memcmp(ka.data(), kb.data(), ka.size_bytes()) != 0);
  commit(a, fa);
  commit(b, fb);
  const std::string bytes_a = slurp(fa), bytes_b = slurp(fb);
  REQUIRE(bytes_a.size() > 1000);
  CHECK(bytes_a.size() == bytes_b.size());
  CHECK(bytes_a == bytes_b);
  std::filesystem::remove(fa);
  std::filesystem::remove(fb);
}

TEST_CASE("checkpoint: load(save(x)) restores x field by field") {
  const auto file = std::filesystem::temp_directory_path() / "rptdem_ckpt_round_trip.ckpt";
  loaded_sample x = loaded(1500);
  commit(x, file);
  loaded_sample y = loaded(10);  // another state of the same configuration
  REQUIRE(observe(x.s) != observe(y.s));
  restore(y, file);
  CHECK(observe(x.s) == observe(y.s));
  CHECK(x.pr.index == y.pr.index);
  CHECK(x.pr.stage_step == y.pr.stage_step);
  // What a host cannot read (moments, wall states, neighbour references) shows in the steps.
  for (int k = 0; k < 300; ++k) {
    x.pr.advance(x.s);
    y.pr.advance(y.s);
  }
  CHECK(observe(x.s) == observe(y.s));
  std::filesystem::remove(file);
}

TEST_CASE("checkpoint: the layout of version 4 (records as their bytes) still loads") {
  const auto file = std::filesystem::temp_directory_path() / "rptdem_ckpt_v4.ckpt";
  loaded_sample x = loaded(1500);
  {
    io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), 4);
    test::raw_saver<io::checkpoint_writer> a{{w}};
    engine::detail::state_fields(x.s, a);
    engine::save(x.pr, w);
    w.commit(file);
  }
  loaded_sample y = loaded(10);
  restore(y, file);
  CHECK(observe(x.s) == observe(y.s));
  for (int k = 0; k < 300; ++k) {
    x.pr.advance(x.s);
    y.pr.advance(y.s);
  }
  CHECK(observe(x.s) == observe(y.s));
  // A version newer than this build is refused, naming both versions.
  {
    io::checkpoint_writer w(engine::checkpoint_kind<hyb2>(), engine::checkpoint_version + 1);
    engine::save(x.s, w);
    w.commit(file);
  }
  try {
    io::checkpoint_reader r(file, engine::checkpoint_kind<hyb2>(), engine::checkpoint_version);
    FAIL("a newer checkpoint was opened");
  } catch (const io::checkpoint_error& e) {
    const std::string what = e.what();
    CHECK(what.find("version " + std::to_string(engine::checkpoint_version + 1)) != std::string::npos);
    CHECK(what.find("up to " + std::to_string(engine::checkpoint_version)) != std::string::npos);
  }
  std::filesystem::remove(file);
}
#endif
