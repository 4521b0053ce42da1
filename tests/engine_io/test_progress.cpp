// Progress line: rate limiting, in-place rewriting, plain lines, steps/s and ETA.
#include "io/progress.hpp"

#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace rptdem::io;

namespace {

// A progress printer writing into a temporary FILE*, driven by a fake clock.
struct harness {
  std::FILE* f = std::tmpfile();
  double t = 0;
  progress p;
  harness(progress::mode m, bool quiet = false, double plain_interval_s = 10.0)
      : p(progress::options{.quiet = quiet, .stream = f, .style = m, .tty_interval_s = 0.25,
                            .plain_interval_s = plain_interval_s, .clock = [this] { return t; }}) {}
  ~harness() { std::fclose(f); }
  std::string text() {
    std::fflush(f);
    std::rewind(f);
    std::string s;
    int c;
    while ((c = std::fgetc(f)) != EOF) s += static_cast<char>(c);
    return s;
  }
};

std::size_t count(const std::string& s, char c) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), c)); }

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t nl; (nl = s.find('\n', at)) != std::string::npos; at = nl + 1)
    out.push_back(s.substr(at, nl - at));
  return out;
}

}  // namespace

TEST_CASE("progress: plain mode prints at most every 10 s, and at each new stage") {
  harness h(progress::mode::plain);
  REQUIRE(h.f);
  for (int i = 0; i <= 250; ++i) {  // 25 s in steps of 0.1 s
    h.t = 0.1 * i;
    h.p.update({.stage = "stage 1/5", .fraction = h.t / 100, .step = 100 * i});
  }
  // Prints at t = 0 (first call), 10, 20.
  CHECK(count(h.text(), '\n') == 3);
  CHECK(count(h.text(), '\r') == 0);
  h.t = 25.05;
  h.p.update({.stage = "stage 2/5", .fraction = 0.0, .step = 25100});
  CHECK(count(h.text(), '\n') == 4);
  h.p.finish({.stage = "stage 2/5", .fraction = 1.0, .step = 26000});
  CHECK(count(h.text(), '\n') == 5);
}

TEST_CASE("progress: tty mode rewrites one line in place, at most 4 times a second") {
  harness h(progress::mode::tty);
  REQUIRE(h.f);
  for (int i = 0; i <= 100; ++i) {  // 1 s in steps of 0.01 s
    h.t = 0.01 * i;
    h.p.update({.stage = "hold", .fraction = 0.5, .step = i});
  }
  const std::string s = h.text();
  CHECK(count(s, '\n') == 0);
  CHECK(count(s, '\r') >= 4);
  CHECK(count(s, '\r') <= 5);  // t = 0, 0.25, 0.5, 0.75, 1.0
  h.p.message("crack burst");
  h.p.finish({.stage = "hold", .fraction = 1.0, .step = 200});
  const std::string e = h.text();
  CHECK(e.find("crack burst\n") != std::string::npos);
  CHECK(e.back() == '\n');
}

TEST_CASE("progress: steps per second and ETA come from the clock") {
  harness h(progress::mode::plain);
  h.t = 100;
  h.p.update({.stage = "creep", .fraction = 0.0, .step = 0});
  h.t = 110;  // 10 s later, 2500 steps, a quarter done -> 250 steps/s, 30 s to go
  h.p.update({.stage = "creep", .fraction = 0.25, .strain = 0.00231, .broken_bonds = 12, .step = 2500});
  const std::string s = h.text();
  CHECK(s.find("250 steps/s") != std::string::npos);
  CHECK(s.find("ETA 0:00:30") != std::string::npos);
  CHECK(s.find(" 25.0%") != std::string::npos);
  CHECK(s.find("strain 0.231%") != std::string::npos);
  CHECK(s.find("broken 12") != std::string::npos);
  // The first print of a new stage has no elapsed time to extrapolate from: no ETA.
  h.t = 111;
  h.p.update({.stage = "next", .fraction = 0.01, .step = 2600});
  const std::string t = h.text().substr(s.size());
  CHECK(t.find("next") != std::string::npos);
  CHECK(t.find("ETA") == std::string::npos);
  // Under 1 % done (a creep stage's load step: wall seconds, hardly any lab time) the
  // extrapolation would read days: no ETA either, until 1 % is done.
  h.t = 131;
  h.p.update({.stage = "next", .fraction = 2e-5, .step = 7600});
  const std::string u = h.text().substr(s.size() + t.size());
  CHECK(u.find("next") != std::string::npos);
  CHECK(u.find("ETA") == std::string::npos);
  h.t = 151;  // 40 s in the stage, 2 % done -> 1960 s to go
  h.p.update({.stage = "next", .fraction = 0.02, .step = 12600});
  CHECK(h.text().substr(s.size() + t.size() + u.size()).find("ETA 0:32:40") != std::string::npos);
}

TEST_CASE("progress: quiet prints nothing") {
  harness h(progress::mode::tty, true);
  h.p.update({.stage = "x", .fraction = 0.5});
  h.p.message("hello");
  h.p.finish({.stage = "x"});
  CHECK(h.text().empty());
  CHECK_FALSE(h.p.enabled());
}

TEST_CASE("progress: durations and the formatted line") {
  CHECK(progress::format_duration(0) == "0:00:00");
  CHECK(progress::format_duration(3661) == "1:01:01");
  CHECK(progress::format_duration(99 * 3600 + 59) == "99:00:59");
  CHECK(progress::format_duration(100 * 3600) == "4d 4:00:00");
  CHECK(progress::format_duration(-1) == "?");
  const std::string line = progress::format({.stage = "genesis"}, std::nan(""), std::nan(""));
  CHECK(line == "genesis");
}

TEST_CASE("progress: in a log, one plain line per interval: stage, %, steps/s, ETA") {
  harness h(progress::mode::automatic, false, 2.0);  // a tmpfile is no terminal
  REQUIRE(h.f);
  CHECK_FALSE(h.p.is_tty());
  for (int i = 0; i <= 200; ++i) {  // 20 s in steps of 0.1 s, 1000 steps/s, a 40 s stage
    h.t = i / 10.0;
    h.p.update({.stage = "creep 1/2", .fraction = h.t / 40, .strain = 1e-3, .step = 100 * i});
  }
  const std::string s = h.text();
  CHECK(count(s, '\r') == 0);
  const auto lines = lines_of(s);
  REQUIRE(lines.size() == 11);  // t = 0, 2, ..., 20
  CHECK(s.back() == '\n');
  for (std::size_t k = 0; k < lines.size(); ++k) {
    CAPTURE(lines[k]);
    CHECK(lines[k].rfind("creep 1/2  ", 0) == 0);
    CHECK(lines[k].find('%') != std::string::npos);
    if (k == 0) continue;  // the first line, at step 0, has no step count, rate or ETA yet
    CHECK(lines[k].find("step " + std::to_string(2000 * k)) != std::string::npos);
    CHECK(lines[k].find("1e+03 steps/s") != std::string::npos);
    CHECK(lines[k].find("ETA ") != std::string::npos);
  }
  CHECK(lines[5].find(" 25.0%") != std::string::npos);  // t = 10 s
  CHECK(lines[5].find("ETA 0:00:30") != std::string::npos);
  // The last line of a stage at the step just printed is not repeated; a later one is.
  h.p.finish({.stage = "creep 1/2", .fraction = 0.5, .step = 20000});
  CHECK(lines_of(h.text()).size() == 11);
  h.t = 20.5;
  h.p.message("stage 1 held");
  h.p.finish({.stage = "creep 1/2", .fraction = 0.51, .step = 20500});
  const auto all = lines_of(h.text());
  REQUIRE(all.size() == 13);
  CHECK(all[11] == "stage 1 held");
  CHECK(all[12].find("step 20500") != std::string::npos);
  CHECK(count(h.text(), '\r') == 0);
}

TEST_CASE("progress: the log's interval is the option's, whatever the update rate") {
  for (const double interval : {0.5, 2.5, 10.0}) {
    CAPTURE(interval);
    harness h(progress::mode::plain, false, interval);
    for (int i = 0; i <= 3000; ++i) {  // 30 s in steps of 10 ms
      h.t = i / 100.0;
      h.p.update({.stage = "hold", .fraction = h.t / 60, .step = i});
    }
    const std::string s = h.text();
    CHECK(count(s, '\r') == 0);
    // One line at t = 0, then one per interval (steps of 10 ms land on it exactly).
    CHECK(lines_of(s).size() == 1 + static_cast<std::size_t>(std::floor(30.0 / interval)));
  }
}
