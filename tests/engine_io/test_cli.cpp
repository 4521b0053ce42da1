// Command-line parsing: every option, repeatable --set, and clear errors.
#include "io/cli.hpp"

#include "test_support.hpp"

using namespace rptdem::io;

namespace {

cli_result parse(std::vector<std::string> args, const cli_info& info = {}) {
  args.insert(args.begin(), "prog");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return parse_cli(static_cast<int>(argv.size()), argv.data(), info);
}

}  // namespace

TEST_CASE("cli: all options parse into the struct") {
  io_test::scratch_dir d;
  io_test::spit(d / "c.toml", "");
  io_test::spit(d / "r.ckpt", "x");
  const auto r = parse({"--config", (d / "c.toml").string(), "--preset", "quick", "--set",
                        "a.b=1", "--set", "c=[1, 2]", "--out", "results/x", "--restart",
                        (d / "r.ckpt").string(), "--threads", "2", "--quiet"});
  REQUIRE_MESSAGE(!r.should_exit, r.message);
  CHECK(r.options.config_file == d / "c.toml");
  CHECK(r.options.preset == "quick");
  CHECK(r.options.overrides == std::vector<std::string>{"a.b=1", "c=[1, 2]"});
  CHECK(r.options.out_dir == "results/x");
  CHECK(r.options.restart == d / "r.ckpt");
  CHECK(r.options.threads == 2);
  CHECK(r.options.quiet);
  const config_sources s = r.options.sources();
  CHECK(s.preset == "quick");
  CHECK(s.file == d / "c.toml");
  CHECK(s.overrides.size() == 2);
}

TEST_CASE("cli: defaults when nothing is given") {
  const auto r = parse({}, {.program = "ucmct", .default_out = "out/ucmct"});
  REQUIRE(!r.should_exit);
  CHECK(r.options.out_dir == "out/ucmct");
  CHECK(r.options.config_file.empty());
  CHECK(r.options.preset.empty());
  CHECK(r.options.overrides.empty());
  CHECK(r.options.restart.empty());
  CHECK(r.options.threads == 0);
  CHECK_FALSE(r.options.quiet);
}

TEST_CASE("cli: --set keeps command-line order and takes one value per use") {
  const auto r = parse({"--set", "x=1", "--set=y=2", "--set", "x=3"});
  REQUIRE_MESSAGE(!r.should_exit, r.message);
  CHECK(r.options.overrides == std::vector<std::string>{"x=1", "y=2", "x=3"});
  // A second word after --set is not swallowed as another override: it is a stray argument.
  const auto stray = parse({"--set", "x=1", "y=2"});
  CHECK(stray.should_exit);
  CHECK(stray.exit_code != 0);
  CHECK(stray.message.find("y=2") != std::string::npos);
}

TEST_CASE("cli: --help and --keys exit 0 with their text") {
  schema s;
  s.real("sample.width", 0.05, "m", "specimen width");
  const auto h = parse({"--help"}, {.program = "ucmct", .description = "UCMCT on slate", .keys = &s});
  CHECK(h.should_exit);
  CHECK(h.exit_code == 0);
  for (const char* part : {"UCMCT on slate", "--config", "--preset", "--set", "--out", "--restart",
                           "--threads", "--quiet", "--keys"}) {
    CAPTURE(part);
    CHECK(h.message.find(part) != std::string::npos);
  }
  const auto k = parse({"--keys"}, {.keys = &s});
  CHECK(k.should_exit);
  CHECK(k.exit_code == 0);
  CHECK(k.message.find("sample.width") != std::string::npos);
  CHECK(k.message.find("specimen width") != std::string::npos);
  // Without a schema there is no --keys option.
  CHECK(parse({"--keys"}).exit_code != 0);
}

TEST_CASE("cli: errors are clear and name the argument") {
  struct bad {
    std::vector<std::string> args;
    std::string fragment;
  };
  const bad cases[] = {
      {{"--bogus"}, "--bogus"},
      {{"--set", "novalue"}, "novalue"},
      {{"--set", "=3"}, "empty key"},
      {{"--threads", "0"}, "--threads"},
      {{"--threads", "two"}, "--threads"},
      {{"--threads"}, "--threads"},
      {{"--config", "/definitely/not/here.toml"}, "/definitely/not/here.toml"},
      {{"--restart", "/definitely/not/here.ckpt"}, "/definitely/not/here.ckpt"},
      {{"positional"}, "positional"},
  };
  for (const auto& b : cases) {
    CAPTURE(b.args.front());
    const auto r = parse(b.args);
    CHECK(r.should_exit);
    CHECK(r.exit_code != 0);
    CHECK(r.message.find(b.fragment) != std::string::npos);
    CHECK(r.message.find("--help") != std::string::npos);
  }
}

TEST_CASE("run_cli: resolves the config, runs the body, turns exceptions into exit code 1") {
  schema s;
  s.real("sample.width", 0.05, "m", "specimen width", checks::positive());
  const cli_info info{.program = "prog", .keys = &s};
  auto run = [&](std::vector<std::string> args, int body_rc, bool body_throws, double& seen) {
    args.insert(args.begin(), "prog");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    return run_cli(static_cast<int>(argv.size()), argv.data(), info,
                   [&](const config& c, const cli_options&) {
                     seen = c.get<double>("sample.width");
                     if (body_throws) throw std::runtime_error("body failed");
                     return body_rc;
                   });
  };
  double seen = 0.0;
  CHECK(run({"--set", "sample.width=0.02"}, 7, false, seen) == 7);  // the body's code passes
  CHECK(seen == 0.02);
  seen = 0.0;
  CHECK(run({"--help"}, 7, false, seen) == 0);                      // printed, body not run
  CHECK(seen == 0.0);
  const int usage = parse({"--bogus"}, info).exit_code;              // usage error: the parser's code
  CHECK(usage != 0);
  CHECK(run({"--bogus"}, 7, false, seen) == usage);
  CHECK(run({"--set", "sample.width=-1"}, 7, false, seen) == 1);    // a bad value, named
  CHECK(seen == 0.0);
  CHECK(run({}, 7, true, seen) == 1);                               // the body threw
  CHECK(seen == 0.05);
  CHECK_THROWS_AS(run_cli(0, nullptr, {.program = "prog"}, [](const config&, const cli_options&) { return 0; }),
                  std::logic_error);
}

TEST_CASE("run_cli: the thread count is --threads, else the schema's threads key") {
  schema s;
  s.integer("output.threads_hint", 1, "-", "threads when --threads is not given", checks::positive());
  const cli_info info{.program = "prog", .keys = &s, .threads_key = "output.threads_hint"};
  auto threads = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "prog");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    int seen = -1;
    run_cli(static_cast<int>(argv.size()), argv.data(), info,
            [&](const config&, const cli_options& o) { return seen = o.threads, 0; });
    return seen;
  };
  CHECK(threads({"--threads", "2"}) == 2);
  CHECK(threads({}) == 1);
  CHECK(threads({"--set", "output.threads_hint=3"}) == 3);
}
