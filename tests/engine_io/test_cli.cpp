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

TEST_CASE("cli: --progress-interval sets the log's interval; it must be a positive number") {
  const auto d = parse({});
  REQUIRE(!d.should_exit);
  CHECK(d.options.progress_interval_s == 10.0);
  CHECK(d.options.progress_options().plain_interval_s == 10.0);
  const auto r = parse({"--progress-interval", "2.5", "--quiet"});
  REQUIRE_MESSAGE(!r.should_exit, r.message);
  CHECK(r.options.progress_interval_s == 2.5);
  const progress::options p = r.options.progress_options();
  CHECK(p.plain_interval_s == 2.5);
  CHECK(p.quiet);
  CHECK(p.stream == stderr);
  for (const char* bad : {"0", "-1", "nan", "inf", "abc", "1s", ""}) {
    CAPTURE(bad);
    const auto e = parse({"--progress-interval", bad});
    CHECK(e.should_exit);
    CHECK(e.exit_code != 0);
    CHECK(e.message.find("--progress-interval") != std::string::npos);
    CHECK(e.message.find("seconds") != std::string::npos);
  }
}

namespace {

// A program's built-in config file with two described presets.
constexpr std::string_view builtin_text =
    "[sample]\nheight = 0.3\n"
    "[preset.quick]\ndescription = \"small and fast\"\nsample.width = 0.02\n"
    "[preset.big]\ndescription = \"the full specimen\"\nsample.width = 0.5\n";

schema width_height() {
  schema s;
  s.real("sample.width", 0.05, "m", "specimen width", checks::positive());
  s.real("sample.height", 0.1, "m", "specimen height", checks::positive());
  return s;
}

}  // namespace

TEST_CASE("cli: without --config the built-in file is the file layer; --config replaces it") {
  const schema s = width_height();
  const cli_info info{.program = "prog", .keys = &s, .builtin = {"case.toml", builtin_text}};
  const auto r = parse({"--preset", "quick", "--set", "sample.height=0.4"}, info);
  REQUIRE_MESSAGE(!r.should_exit, r.message);
  const config c = config::resolve(s, r.options.sources());
  CHECK(c.get<double>("sample.width") == 0.02);
  CHECK(c.origin("sample.width") == "preset 'quick' in built-in file 'case.toml'");
  CHECK(c.get<double>("sample.height") == 0.4);  // --set over the file
  const config f = config::resolve(s, parse({}, info).options.sources());
  CHECK(f.get<double>("sample.height") == 0.3);
  CHECK(f.origin("sample.height") == "built-in file 'case.toml'");
  CHECK(f.get<double>("sample.width") == 0.05);  // no preset: its tables are definitions
  // --config FILE replaces the built-in file: neither its keys nor its presets apply.
  io_test::scratch_dir d;
  io_test::spit(d / "mine.toml", "[preset.mine]\nsample.width = 0.07\n");
  const auto m = parse({"--config", (d / "mine.toml").string(), "--preset", "mine"}, info);
  REQUIRE_MESSAGE(!m.should_exit, m.message);
  const config g = config::resolve(s, m.options.sources());
  CHECK(g.get<double>("sample.width") == 0.07);
  CHECK(g.get<double>("sample.height") == 0.1);
  const auto q = parse({"--config", (d / "mine.toml").string(), "--preset", "quick"}, info);
  CHECK_THROWS_WITH_AS(config::resolve(s, q.options.sources()),
                       doctest::Contains("unknown preset 'quick'"), config_error);
  // The help footer states the layers with the built-in file.
  const auto h = parse({"--help"}, info);
  CHECK(h.message.find("else the built-in case.toml") != std::string::npos);
  CHECK(h.message.find("--list-presets") != std::string::npos);
}

TEST_CASE("cli: --list-presets prints one line per preset, of the file in use, and exits 0") {
  const schema s = width_height();
  const cli_info info{.program = "prog", .keys = &s, .builtin = {"case.toml", builtin_text}};
  const auto r = parse({"--list-presets"}, info);
  CHECK(r.should_exit);
  CHECK(r.exit_code == 0);
  CHECK(r.message == "big    the full specimen\nquick  small and fast\n");
  // --keys lists the same names after the keys.
  const auto k = parse({"--keys"}, info);
  CHECK(k.exit_code == 0);
  CHECK(k.message.find("sample.width") != std::string::npos);
  CHECK(k.message.find("presets: big quick") != std::string::npos);
  // With --config, that file's presets; a file that does not parse is an error naming it.
  io_test::scratch_dir d;
  io_test::spit(d / "mine.toml", "[preset.mine]\nsample.width = 0.07\n");
  io_test::spit(d / "broken.toml", "[preset.mine\n");
  const auto m = parse({"--config", (d / "mine.toml").string(), "--list-presets"}, info);
  CHECK(m.exit_code == 0);
  CHECK(m.message == "mine\n");
  const auto b = parse({"--config", (d / "broken.toml").string(), "--list-presets"}, info);
  CHECK(b.should_exit);
  CHECK(b.exit_code == 1);
  CHECK(b.message.find("prog: rptdem config: cannot parse file") != std::string::npos);
  CHECK(b.message.find("broken.toml") != std::string::npos);
  // Without a schema there is no --list-presets option; without presets it says so.
  CHECK(parse({"--list-presets"}).exit_code != 0);
  CHECK(parse({"--list-presets"}, {.keys = &s}).message == "no presets\n");
}
