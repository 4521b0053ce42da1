// The team of a step (engine/thread_team.hpp): with step times given, the choice goes to the
// faster of 1 and N threads (N only when it saves the margin), a losing probe ends early, a
// change of the machine is followed at once, and the cutoff and the fixed-team switch are
// honoured.
#include <doctest/doctest.h>

#include "engine/thread_team.hpp"

#include <omp.h>

using rptdem::engine::thread_team;

namespace {
constexpr std::size_t big = 1u << 20;  // above any cutoff

struct run_result {
  int last = 0;            // the team of the last step
  int steps_on_slow = 0;   // steps run on the slower team after the first decision
  int decisions = 0;
};
// Runs `steps` steps that take one_s on 1 thread and team_s on the full team.
run_result run(thread_team& t, int steps, double one_s, double team_s) {
  run_result r;
  const bool team_faster = team_s < one_s;
  int first_decision = -1;
  for (int k = 0; k < steps; ++k) {
    const int n = t.size(big);
    r.last = n;
    if (t.team_step() > 0.0 && first_decision < 0) first_decision = k;
    if (first_decision >= 0 && (n > 1) != team_faster) ++r.steps_on_slow;
    t.took(n > 1 ? team_s : one_s, true);
  }
  r.decisions = first_decision;
  return r;
}
}  // namespace

TEST_CASE("thread team: the faster team wins, and a losing probe is short") {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  rptdem::engine::adapt_threads = true;
  SUBCASE("2 threads at 0.55 of 1 thread's time: 2") {
    thread_team t;
    const auto r = run(t, 20000, 1e-3, 0.55e-3);
    CHECK(r.last == 2);
    CHECK(t.serial_step() == doctest::Approx(1e-3));
    CHECK(t.team_step() == doctest::Approx(0.55e-3));
    // After the first decision only probes run on 1 thread: 2 steps each (lost early).
    CHECK(r.steps_on_slow < 40);
  }
  SUBCASE("2 threads 6 times slower (a loaded machine): 1") {
    thread_team t;
    const auto r = run(t, 20000, 0.4e-3, 2.4e-3);
    CHECK(r.last == 1);
    CHECK(r.steps_on_slow < 40);
  }
  SUBCASE("2 threads within the margin of 1: 1, the other users keep the core") {
    thread_team t;
    CHECK(run(t, 20000, 1e-3, 0.95e-3).last == 1);
  }
  SUBCASE("the machine changes: the choice follows") {
    thread_team t;
    CHECK(run(t, 20000, 1e-3, 3e-3).last == 1);
    CHECK(run(t, 200000, 1e-3, 0.5e-3).last == 2);
  }
  SUBCASE("other work starts: the team gives way within a few steps, not at the next probe") {
    thread_team t;
    CHECK(run(t, 200000, 1e-3, 0.5e-3).last == 2);
    int k = 0;
    for (; k < 1000 && t.size(big) == 2; ++k) t.took(10e-3, true);
    MESSAGE("steps on the slowed team: " << k);
    CHECK(k < 20);
    CHECK(run(t, 1000, 1e-3, 10e-3).last == 1);
  }
  SUBCASE("rebuild steps are not counted") {
    thread_team t;
    for (int k = 0; k < 20000; ++k) {
      const int n = t.size(big);
      // Every 10th step rebuilds and takes long on 2 threads: ignored.
      if (k % 10 == 0) t.took(n > 1 ? 1.0 : 1e-3, false);
      else t.took(n > 1 ? 0.5e-3 : 1e-3, true);
    }
    CHECK(t.size(big) == 2);
  }
  SUBCASE("below the cutoff, and with one thread, a step runs on 1") {
    thread_team t;
    CHECK(t.size(10) == 1);
    omp_set_num_threads(1);
    CHECK(t.size(big) == 1);
  }
  SUBCASE("a fixed team is the full team") {
    rptdem::engine::adapt_threads = false;
    thread_team t;
    CHECK(run(t, 20000, 0.4e-3, 2.4e-3).last == 2);
    rptdem::engine::adapt_threads = true;
  }
  omp_set_num_threads(saved);
}
