// Output folders: a finished or unfinished run is never replaced without --force, never
// mixed with another, and a restart continues only a run of the same configuration.
#include "io/run_folder.hpp"

#include "io/config.hpp"
#include "io/errors.hpp"

#include "test_support.hpp"

#include <string>

using namespace rptdem::io;
using io_test::scratch_dir;
using io_test::slurp;
using io_test::spit;
namespace fs = std::filesystem;

namespace {

schema run_schema() {
  schema s;
  s.real("sample.width", 0.05, "m", "specimen width", checks::positive());
  s.integer("checkpoint.every", 100, "steps", "checkpoint interval", checks::non_negative());
  return s;
}

std::string first_line(const fs::path& p) {
  const std::string t = slurp(p);
  return t.substr(0, t.find('\n'));
}

template <class F>
std::string io_error_of(F&& f) {
  try {
    f();
  } catch (const io_error& e) {
    return e.what();
  }
  FAIL("no io_error thrown");
  return {};
}

}  // namespace

TEST_CASE("run folder: a fresh run creates the folder and records its state") {
  scratch_dir d;
  const config cfg(run_schema());
  const fs::path out = d / "run";
  {
    run_folder f(out, cfg, "demo", false, false);
    CHECK(first_line(run_folder::state_file(out)) == "running");
    f.mark(run_state::finished);
    CHECK(slurp(run_folder::state_file(out)) == "finished\ndemo\n");
  }
  CHECK(first_line(run_folder::state_file(out)) == "finished");
  {
    run_folder f(d / "ended_by_error", cfg, "demo", false, false);
  }  // released without a verdict: the run did not finish
  CHECK(first_line(run_folder::state_file(d / "ended_by_error")) == "failed");
}

TEST_CASE("run folder: a finished run is refused, and moved aside whole with force") {
  scratch_dir d;
  const config cfg(run_schema());
  const fs::path out = d / "run";
  run_folder(out, cfg, "demo", false, false).mark(run_state::finished);
  spit(out / "history.csv", "step\n1\n");
  const std::string msg = io_error_of([&] { run_folder(out, cfg, "demo", false, false); });
  CHECK(msg.find("holds a finished run") != std::string::npos);
  CHECK(msg.find("--force") != std::string::npos);
  CHECK(slurp(out / "history.csv") == "step\n1\n");  // untouched
  {
    run_folder f(out, cfg, "demo", false, true);
    CHECK(!fs::exists(out / "history.csv"));  // the new run starts from an empty folder
    CHECK(slurp(d / "run.previous/history.csv") == "step\n1\n");
    f.mark(run_state::finished);
  }
  // Again with force: the older .previous (a run) is replaced by this one.
  spit(out / "history.csv", "step\n2\n");
  run_folder(out, cfg, "demo", false, true).mark(run_state::finished);
  CHECK(slurp(d / "run.previous/history.csv") == "step\n2\n");
  // A DIR.previous that holds no run is never removed.
  fs::remove_all(d / "run.previous");
  fs::create_directories(d / "run.previous");
  spit(d / "run.previous/notes.txt", "mine");
  CHECK(io_error_of([&] { run_folder(out, cfg, "demo", false, true); }).find("holds no run") !=
        std::string::npos);
  CHECK(slurp(d / "run.previous/notes.txt") == "mine");
}

TEST_CASE("run folder: folders written before run_state are recognised by their files") {
  scratch_dir d;
  const config cfg(run_schema());
  fs::create_directories(d / "old");
  spit(d / "old/summary.json", "{}");
  CHECK(io_error_of([&] { run_folder(d / "old", cfg, "demo", false, false); })
            .find("a finished run") != std::string::npos);
  fs::create_directories(d / "partial");
  spit(d / "partial/history.csv", "step\n");
  spit(d / "partial/restart.ckpt", "x");
  const std::string m = io_error_of([&] { run_folder(d / "partial", cfg, "demo", false, false); });
  CHECK(m.find("an earlier run's output") != std::string::npos);
  CHECK(m.find("--restart") != std::string::npos);
  // A folder of unrelated files holds no run: a run may write there.
  fs::create_directories(d / "mine");
  spit(d / "mine/notes.txt", "x");
  CHECK_NOTHROW(run_folder(d / "mine", cfg, "demo", false, false).mark(run_state::finished));
  CHECK(slurp(d / "mine/notes.txt") == "x");
}

TEST_CASE("run folder: a run in progress locks its folder, even against force") {
  scratch_dir d;
  const config cfg(run_schema());
  run_folder live(d / "run", cfg, "demo", false, false);
  CHECK(io_error_of([&] { run_folder(d / "run", cfg, "demo", false, true); })
            .find("in use by a run in progress") != std::string::npos);
  CHECK(io_error_of([&] { run_folder(d / "run", cfg, "demo", true, false); })
            .find("in use by a run in progress") != std::string::npos);
  CHECK(first_line(run_folder::state_file(d / "run")) == "running");
}

TEST_CASE("run folder: a restart continues an unfinished run of the same values only") {
  scratch_dir d;
  const schema s = run_schema();
  config cfg(s);
  cfg.apply_override("checkpoint.every=5");
  const fs::path out = d / "run";
  {
    run_folder f(out, cfg, "demo", false, false);
    spit(out / "config.toml", cfg.to_toml());
    f.mark(run_state::stopped);
  }
  // Same values from another source, another checkpoint interval: accepted.
  config same(s);
  same.apply_override("sample.width=0.05");
  CHECK_NOTHROW(run_folder(out, same, "demo", true, false).mark(run_state::stopped));
  config other(s);
  other.apply_override("sample.width=0.06");
  const std::string m = io_error_of([&] { run_folder(out, other, "demo", true, false); });
  CHECK(m.find("another configuration") != std::string::npos);
  CHECK(m.find("'sample.width' is 0.05 [m] there and 0.06 [m] here") != std::string::npos);
  CHECK(first_line(run_folder::state_file(out)) == "stopped");  // the refusal changed nothing
  // A finished run is not continued without force.
  run_folder(out, same, "demo", true, false).mark(run_state::finished);
  CHECK(io_error_of([&] { run_folder(out, same, "demo", true, false); })
            .find("holds a finished run") != std::string::npos);
  CHECK_NOTHROW(run_folder(out, same, "demo", true, true).mark(run_state::finished));
  // A fresh run into a stopped one names the way to resume it.
  run_folder(out, same, "demo", true, true).mark(run_state::stopped);
  spit(out / "restart.ckpt", "x");
  const std::string r = io_error_of([&] { run_folder(out, cfg, "demo", false, false); });
  CHECK(r.find("an unfinished run (stopped)") != std::string::npos);
  CHECK(r.find("--restart " + (out / "restart.ckpt").string()) != std::string::npos);
}

TEST_CASE("run folder: a file in the way is an error naming it") {
  scratch_dir d;
  spit(d / "file", "x");
  CHECK(io_error_of([&] { run_folder(d / "file", config(run_schema()), "demo", false, false); })
            .find("is not a directory") != std::string::npos);
}
