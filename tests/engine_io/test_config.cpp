// Config schema and layering: precedence, error messages, TOML round trip.
#include "io/config.hpp"

#include "test_support.hpp"

#include <bit>
#include <cmath>
#include <limits>

using namespace rptdem::io;
using io_test::scratch_dir;
using io_test::spit;

namespace {

schema demo_schema() {
  schema s;
  s.real("sample.width", 0.05, "m", "specimen width", checks::positive());
  s.real("sample.height", 0.10, "m", "specimen height", checks::positive());
  s.real("loading.rate", 1.0, "1/s", "strain rate");
  s.real("loading.target", 2.0, "Pa", "servo target");
  s.integer("run.seed", 7, "-", "random seed", checks::non_negative());
  s.boolean("run.rpt", true, "RPT on");
  s.string("case.name", "ucmct", "case name", checks::one_of({"ucmct", "dsct", "tunnel"}));
  s.string("case.note", "", "free text");
  s.real_array("stages.ratio", {0.5, 0.6}, "-", "stage stress ratios", checks::in_range(0, 1));
  s.real("dt_factor", 0.8, "-", "time step safety factor", checks::in_range(0, 1));
  s.add_preset("quick", "[sample]\nwidth = 0.02\nheight = 0.04\n[loading]\nrate = 10.0\ntarget = 20.0\n");
  return s;
}

// Checks that what() contains every fragment; names the missing one on failure.
void message_has(const std::exception& e, std::initializer_list<std::string> parts) {
  const std::string w = e.what();
  for (const auto& p : parts) {
    INFO("message: " << w);
    CHECK_MESSAGE(w.find(p) != std::string::npos, "missing fragment: " << p);
  }
}

template <class F>
config_error catch_config_error(F&& f) {
  try {
    f();
  } catch (const config_error& e) {
    return e;
  }
  FAIL("no config_error thrown");
  return config_error("", "", "");
}

}  // namespace

TEST_CASE("config: defaults < preset < file < --set, each origin recorded") {
  scratch_dir d;
  // width only from the default; height from the preset; rate from the file; target from --set.
  spit(d / "c.toml", "[loading]\nrate = 100.0\ntarget = 200.0\n");
  const config c = config::resolve(demo_schema(), {.preset = "quick",
                                                   .file = d / "c.toml",
                                                   .overrides = {"loading.target=2000"}});
  CHECK(c.get<double>("sample.width") == 0.02);    // preset over default
  CHECK(c.get<double>("sample.height") == 0.04);   // preset
  CHECK(c.get<double>("loading.rate") == 100.0);   // file over preset
  CHECK(c.get<double>("loading.target") == 2000.0);  // --set over file over preset
  CHECK(c.get<std::int64_t>("run.seed") == 7);     // default
  CHECK(c.origin("run.seed") == "default");
  CHECK(c.origin("sample.height") == "preset 'quick'");
  CHECK(c.origin("loading.rate").find("c.toml") != std::string::npos);
  CHECK(c.origin("loading.target") == "--set loading.target=2000");

  // Without the preset the file still beats the defaults.
  const config c2 = config::resolve(demo_schema(), {.file = d / "c.toml"});
  CHECK(c2.get<double>("sample.height") == 0.10);
  CHECK(c2.get<double>("loading.rate") == 100.0);
}

TEST_CASE("config: a [preset.NAME] table in the file wins over the registered preset") {
  scratch_dir d;
  spit(d / "c.toml",
       "[preset.quick.sample]\nwidth = 0.03\n"
       "[preset.mine]\nrun.seed = 99\n"
       "[sample]\nheight = 0.2\n");
  const config a = config::resolve(demo_schema(), {.preset = "quick", .file = d / "c.toml"});
  CHECK(a.get<double>("sample.width") == 0.03);
  CHECK(a.get<double>("loading.rate") == 1.0);  // registered 'quick' not applied at all
  CHECK(a.get<double>("sample.height") == 0.2);
  CHECK(a.origin("sample.width").find("preset 'quick' in file") != std::string::npos);
  const config b = config::resolve(demo_schema(), {.preset = "mine", .file = d / "c.toml"});
  CHECK(b.get<std::int64_t>("run.seed") == 99);
  CHECK(b.get<double>("sample.width") == 0.05);
  // The preset tables are definitions: applying the file alone ignores them.
  const config c = config::resolve(demo_schema(), {.file = d / "c.toml"});
  CHECK(c.get<std::int64_t>("run.seed") == 7);
}

TEST_CASE("config: 'preset' in a file may only hold [preset.NAME] tables") {
  scratch_dir d;
  spit(d / "p.toml", "preset = \"quick\"\n");
  const auto e = catch_config_error([&] { config::resolve(demo_schema(), {.file = d / "p.toml"}); });
  message_has(e, {"'preset' is reserved", "p.toml"});
  spit(d / "p2.toml", "[preset]\nx = 1\n");
  CHECK_THROWS_AS(config::resolve(demo_schema(), {.file = d / "p2.toml"}), config_error);
}

TEST_CASE("config: an unknown preset lists the known ones") {
  const auto e = catch_config_error([] { config::resolve(demo_schema(), {.preset = "slow"}); });
  message_has(e, {"unknown preset 'slow'", "quick"});
}

TEST_CASE("config: unknown key errors name the key, its source, and a near match") {
  scratch_dir d;
  spit(d / "bad.toml", "[sample]\nwidht = 0.05\n");
  const auto e = catch_config_error([&] { config::resolve(demo_schema(), {.file = d / "bad.toml"}); });
  CHECK(e.key() == "sample.widht");
  message_has(e, {"unknown key 'sample.widht'", "bad.toml", "did you mean 'sample.width'"});

  const auto o = catch_config_error([] { config::resolve(demo_schema(), {.overrides = {"nope.key=1"}}); });
  CHECK(o.key() == "nope.key");
  message_has(o, {"unknown key 'nope.key'", "--set nope.key=1"});

  // A table where a value is expected is an unknown key too (sample.width.x).
  spit(d / "bad2.toml", "[sample.width]\nx = 1.0\n");
  const auto t = catch_config_error([&] { config::resolve(demo_schema(), {.file = d / "bad2.toml"}); });
  CHECK(t.key() == "sample.width.x");
}

TEST_CASE("config: a renamed or retired key is an error naming its replacement") {
  schema s = demo_schema();
  s.rename("loading.rate", "rate.strain", "strain rate of the loading");
  s.retire("loading.speed", "rate.strain");
  CHECK(s.find("loading.rate") == nullptr);
  REQUIRE(s.find("rate.strain") != nullptr);
  CHECK(s.find("rate.strain")->unit == "1/s");  // type, default, unit and check stay
  CHECK(s.keys().back().key == "rate.strain");  // beside the keys declared after it
  for (const char* old : {"loading.rate", "loading.speed"}) {
    const auto e = catch_config_error(
        [&] { config::resolve(s, {.overrides = {std::string(old) + "=2.0"}}); });
    CHECK(e.key() == old);
    message_has(e, {"key '" + std::string(old) + "'", "--set", "replaced by 'rate.strain'"});
  }
  scratch_dir d;
  spit(d / "old.toml", "[loading]\nrate = 2.0\n");
  message_has(catch_config_error([&] { config::resolve(s, {.file = d / "old.toml"}); }),
              {"'loading.rate'", "old.toml", "replaced by 'rate.strain'"});
  // Shared code that reads the old name reads the new key.
  const auto c = config::resolve(s, {.overrides = {"rate.strain=3.0"}});
  CHECK(c.get<double>("loading.rate") == 3.0);
  CHECK(c.origin("loading.rate") == "--set rate.strain=3.0");
  CHECK(c.to_toml().find("[rate]\nstrain = 3.0") != std::string::npos);
  CHECK_THROWS_AS(s.rename("no.such", "x.y", ""), std::invalid_argument);
  CHECK_THROWS_AS(s.rename("sample.width", "sample.height", ""), std::invalid_argument);
  CHECK(s.find("sample.width") != nullptr);  // a failed rename changes nothing
  CHECK_THROWS_AS(s.retire("sample.width", "x.y"), std::invalid_argument);
}

TEST_CASE("config: wrong type errors name the key and the expected type") {
  scratch_dir d;
  struct bad_case {
    std::string toml, key, expected, got;
  };
  const bad_case cases[] = {
      {"[sample]\nwidth = \"wide\"\n", "sample.width", "expected double", "got string"},
      {"[run]\nseed = 1.5\n", "run.seed", "expected int", "got double"},
      {"[run]\nrpt = 1\n", "run.rpt", "expected bool", "got int"},
      {"[case]\nname = 3\n", "case.name", "expected string", "got int"},
      {"[stages]\nratio = 0.5\n", "stages.ratio", "expected array of double", "got double"},
      {"[stages]\nratio = [0.5, \"x\"]\n", "stages.ratio", "expected array of double",
       "array containing string"},
      {"dt_factor = true\n", "dt_factor", "expected double", "got bool"},
  };
  for (const auto& bc : cases) {
    CAPTURE(bc.toml);
    spit(d / "t.toml", bc.toml);
    const auto e = catch_config_error([&] { config::resolve(demo_schema(), {.file = d / "t.toml"}); });
    CHECK(e.key() == bc.key);
    message_has(e, {"'" + bc.key + "'", bc.expected, bc.got, "t.toml"});
  }
  // The same through --set.
  const auto s = catch_config_error([] { config::resolve(demo_schema(), {.overrides = {"run.rpt=yes"}}); });
  CHECK(s.key() == "run.rpt");
  message_has(s, {"'run.rpt'", "expected bool", "--set run.rpt=yes"});
}

TEST_CASE("config: an int is accepted where a double is expected, not the reverse") {
  const config c = config::resolve(demo_schema(), {.overrides = {"sample.width=1", "stages.ratio=[0, 1]"}});
  CHECK(c.get<double>("sample.width") == 1.0);
  CHECK(c.get<std::vector<double>>("stages.ratio") == std::vector<double>{0.0, 1.0});
  CHECK_THROWS_AS(config::resolve(demo_schema(), {.overrides = {"run.seed=1.0"}}), config_error);
}

TEST_CASE("config: values failing the schema check are rejected with the requirement") {
  const auto e = catch_config_error([] { config::resolve(demo_schema(), {.overrides = {"sample.width=-1"}}); });
  CHECK(e.key() == "sample.width");
  message_has(e, {"'sample.width' = -1.0 [m]", "--set sample.width=-1", "must be > 0"});

  const auto r = catch_config_error([] { config::resolve(demo_schema(), {.overrides = {"stages.ratio=[0.5, 1.5]"}}); });
  message_has(r, {"'stages.ratio'", "every element must lie in [0, 1]"});

  const auto w = catch_config_error([] { config::resolve(demo_schema(), {.overrides = {"case.name=granite"}}); });
  message_has(w, {"'case.name'", "must be one of: ucmct dsct tunnel"});

  const auto n = catch_config_error([] { config::resolve(demo_schema(), {.overrides = {"run.seed=-3"}}); });
  message_has(n, {"'run.seed' = -3", "must be >= 0"});

  // NaN and inf are not positive numbers.
  CHECK_THROWS_AS(config::resolve(demo_schema(), {.overrides = {"sample.width=nan"}}), config_error);
  CHECK_THROWS_AS(config::resolve(demo_schema(), {.overrides = {"sample.width=inf"}}), config_error);
}

TEST_CASE("config: --set values are TOML, strings may be bare words") {
  const config c = config::resolve(
      demo_schema(), {.overrides = {"case.name=dsct", "case.note=\"a = b, c\"", " run.rpt = false ",
                                    "stages.ratio=[0.5, 0.7, 0.9]", "loading.rate=1e-3",
                                    "run.seed=0x10", "case.note=\"two\""}});
  CHECK(c.get<std::string>("case.name") == "dsct");
  CHECK(c.get<std::string>("case.note") == "two");  // later override wins
  CHECK(c.get<bool>("run.rpt") == false);
  CHECK(c.get<std::vector<double>>("stages.ratio") == std::vector<double>{0.5, 0.7, 0.9});
  CHECK(c.get<double>("loading.rate") == 1e-3);
  CHECK(c.get<int>("run.seed") == 16);

  const auto bad = catch_config_error([] { config::resolve(demo_schema(), {.overrides = {"loading.rate=fast"}}); });
  CHECK(bad.key() == "loading.rate");
  message_has(bad, {"'loading.rate'", "not a TOML value", "expected double"});
  CHECK_THROWS_AS(config::resolve(demo_schema(), {.overrides = {"loading.rate"}}), config_error);
  CHECK_THROWS_AS(config::resolve(demo_schema(), {.overrides = {"=3"}}), config_error);
}

TEST_CASE("config: a TOML syntax error names the file and line") {
  scratch_dir d;
  spit(d / "syntax.toml", "[sample]\nwidth = 0.05\nheight = = 2\n");
  const auto e = catch_config_error([&] { config::resolve(demo_schema(), {.file = d / "syntax.toml"}); });
  message_has(e, {"syntax.toml", "line 3"});
  const auto m = catch_config_error([&] { config::resolve(demo_schema(), {.file = d / "missing.toml"}); });
  message_has(m, {"missing.toml"});
}

TEST_CASE("config: to_toml() reads back to the same values, bit for bit") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  config c(demo_schema());
  c.set("sample.width", 0.1 + 0.2);  // 0.30000000000000004
  c.set("sample.height", 5.442e-15);
  c.set("loading.rate", -0.0);
  c.set("loading.target", 1.0 / 3.0);
  c.set("run.seed", std::int64_t{9007199254740993});  // 2^53 + 1: exact as an integer
  c.set("run.rpt", false);
  c.set("case.note", std::string("quote \" backslash \\ newline \n tab \t unicode \xc3\xa9 # not a comment"));
  c.set("stages.ratio", std::vector<double>{tiny, 1.0 - 1e-16, 0.0});
  c.set("dt_factor", 1.0);

  const std::string text = c.to_toml();
  config back(demo_schema());
  back.apply_toml(text, "to_toml output");
  const schema s = demo_schema();
  for (const auto& k : s.keys()) {
    CAPTURE(k.key);
    CHECK(back.raw(k.key) == c.raw(k.key));
  }
  // operator== on doubles treats -0.0 == 0.0: check the bits too.
  CHECK(std::bit_cast<std::uint64_t>(back.get<double>("loading.rate")) ==
        std::bit_cast<std::uint64_t>(-0.0));
  CHECK(back.get<std::vector<double>>("stages.ratio")[0] == tiny);
  // The comments carry units, descriptions and origins.
  CHECK(text.find("width = 0.30000000000000004  # [m] specimen width (program)") != std::string::npos);
  CHECK(text.find("seed = 9007199254740993") != std::string::npos);
  CHECK(text.find("dt_factor = 1.0") < text.find("[sample]"));  // top-level keys first
}

TEST_CASE("config: typed getters enforce the declared type") {
  const config c(demo_schema());
  CHECK(c.get<int>("run.seed") == 7);
  CHECK_THROWS_AS(c.get<int>("sample.width"), config_error);
  CHECK_THROWS_AS(c.get<double>("run.seed"), config_error);
  CHECK_THROWS_AS(c.get<std::string>("run.rpt"), config_error);
  CHECK_THROWS_AS(c.get<double>("no.such"), config_error);
  config big(demo_schema());
  big.set("run.seed", std::int64_t{1} << 40);
  CHECK_THROWS_AS(big.get<int>("run.seed"), config_error);
  CHECK(big.get<std::int64_t>("run.seed") == (std::int64_t{1} << 40));
}

TEST_CASE("config: schema declaration mistakes are caught") {
  schema s;
  s.real("a.b", 1.0, "m", "x");
  CHECK_THROWS_AS(s.real("a.b", 1.0, "m", "twice"), std::invalid_argument);
  CHECK_THROWS_AS(s.real("a", 1.0, "m", "a is a table"), std::invalid_argument);
  CHECK_THROWS_AS(s.real("a.b.c", 1.0, "m", "a.b is a value"), std::invalid_argument);
  CHECK_THROWS_AS(s.real("preset.x", 1.0, "m", "reserved"), std::invalid_argument);
  CHECK_THROWS_AS(s.real("bad key", 1.0, "m", "space"), std::invalid_argument);
  CHECK_THROWS_AS(s.real("a..c", 1.0, "m", "empty part"), std::invalid_argument);
  CHECK_THROWS_AS(s.real("p", -1.0, "m", "default fails", checks::positive()), std::invalid_argument);
  CHECK_THROWS_AS(s.add({"q", value_type::real, std::int64_t{1}, "", "", {}}), std::invalid_argument);
  CHECK(s.find("a.b") != nullptr);
  CHECK(s.find("a") == nullptr);
  const std::string d = demo_schema().describe();
  CHECK(d.find("sample.width") != std::string::npos);
  CHECK(d.find("array of double") != std::string::npos);
  CHECK(d.find("quick") != std::string::npos);
}

TEST_CASE("config: a rule over several keys names each with its value and origin") {
  schema s = demo_schema();
  s.rule(rules::less("sample.width", "sample.height"));
  s.rule(rules::sum_at_most({"loading.rate", "dt_factor"}, 2.0));
  CHECK_NOTHROW(config::resolve(s, {}));
  const auto e = catch_config_error(
      [&] { config::resolve(s, {.overrides = {"sample.width=0.2"}}); });
  CHECK(e.key() == "sample.width");
  message_has(e, {"'sample.width' = 0.2 [m] (from --set sample.width=0.2)",
                  "'sample.height' = 0.1 [m] (from default)",
                  "sample.width must be < sample.height"});
  const auto f = catch_config_error(
      [&] { config::resolve(s, {.overrides = {"loading.rate=1.5"}}); });
  message_has(f, {"'loading.rate' = 1.5", "'dt_factor' = 0.8", "their sum must be <= 2"});
  // A rule may only read declared keys, and needs a check.
  CHECK_THROWS_AS(s.rule(rules::at_most("sample.width", "no.such")), std::invalid_argument);
  CHECK_THROWS_AS(s.rule({{"sample.width"}, {}}), std::invalid_argument);
}

TEST_CASE("config: checks combine, and positive_at_most bounds an array") {
  schema s;
  s.real_array("r", {0.5}, "-", "ratios", checks::all_of({checks::non_empty(),
                                                            checks::positive_at_most(2.0)}));
  config c(s);
  CHECK_NOTHROW(c.apply_override("r=[2.0, 0.1]"));
  message_has(catch_config_error([&] { c.apply_override("r=[]"); }), {"must not be empty"});
  message_has(catch_config_error([&] { c.apply_override("r=[0.5, 3]"); }),
              {"every element must lie in (0, 2]"});
  message_has(catch_config_error([&] { c.apply_override("r=[0]"); }),
              {"every element must lie in (0, 2]"});
}

TEST_CASE("config: configurations are compared by value, not by text or origin") {
  scratch_dir d;
  const schema s = demo_schema();
  const config a = config::resolve(s, {.preset = "quick", .overrides = {"run.seed=3"}});
  // The same values from other sources: a file written from a, with comments and origins.
  spit(d / "same.toml", "# a comment\n" + a.to_toml());
  config b(s);
  b.apply_file(d / "same.toml");
  CHECK(config_difference(a, b).empty());
  CHECK(a.to_toml() != b.to_toml());  // the text differs (origins), the values do not
  CHECK_NOTHROW(check_checkpoint_config(d / "x.ckpt", a.to_toml(), b));
  b.apply_override("sample.width=0.021");
  const std::string diff = config_difference(a, b);
  CHECK(diff.find("key 'sample.width' is 0.02 [m] there and 0.021 [m] here") == 0);
  CHECK(config_difference(a, b, {"sample."}).empty());
  try {
    check_checkpoint_config(d / "x.ckpt", a.to_toml(), b, {});
    FAIL("no throw");
  } catch (const checkpoint_error& e) {
    message_has(e, {"x.ckpt", "another configuration", "sample.width"});
  }
  // -0 and 0 differ bit for bit; a restart must reproduce the run exactly.
  config z(s), m(s);
  z.apply_override("loading.rate=0.0");
  m.apply_override("loading.rate=-0.0");
  CHECK(!config_difference(z, m).empty());
}

TEST_CASE("config: a built-in file is the file layer when no file is given") {
  constexpr std::string_view text = "[preset.quick]\nsample.width = 0.03\n[loading]\nrate = 5.0\n";
  const builtin_file b{"case.toml", text};
  const config c = config::resolve(demo_schema(), {.preset = "quick", .builtin = b});
  CHECK(c.get<double>("sample.width") == 0.03);  // the file's quick, not the registered one
  CHECK(c.get<double>("sample.height") == 0.10);
  CHECK(c.get<double>("loading.rate") == 5.0);
  CHECK(c.origin("loading.rate") == "built-in file 'case.toml'");
  // A given file replaces it.
  scratch_dir d;
  spit(d / "c.toml", "[loading]\ntarget = 3.0\n");
  const config f = config::resolve(demo_schema(), {.file = d / "c.toml", .builtin = b});
  CHECK(f.get<double>("loading.rate") == 1.0);
  CHECK(f.get<double>("loading.target") == 3.0);
  // Its bad keys are errors naming it.
  const builtin_file bad{"case.toml", "[sample]\nwidht = 0.1\n"};
  const auto e = catch_config_error([&] { config::resolve(demo_schema(), {.builtin = bad}); });
  message_has(e, {"unknown key 'sample.widht'", "built-in file 'case.toml'"});
}

TEST_CASE("config: a preset's description is one line of text and configures nothing") {
  scratch_dir d;
  spit(d / "c.toml",
       "[preset.small]\ndescription = \"a small sample\"\nsample.width = 0.01\n"
       "[preset.plain]\nrun.seed = 3\n");
  const config c = config::resolve(demo_schema(), {.preset = "small", .file = d / "c.toml"});
  CHECK(c.get<double>("sample.width") == 0.01);
  const auto presets = list_presets(demo_schema(), {.file = d / "c.toml"});
  REQUIRE(presets.size() == 3);  // the file's two and the registered quick, by name
  CHECK(presets[0].name == "plain");
  CHECK(presets[0].description.empty());
  CHECK(presets[1].name == "quick");
  CHECK(presets[1].origin == "program");
  CHECK(presets[2].name == "small");
  CHECK(presets[2].description == "a small sample");
  CHECK(presets[2].origin.find("c.toml") != std::string::npos);
  CHECK(describe_presets(presets) == "plain\nquick\nsmall  a small sample\n");
  // A registered preset describes itself the same way.
  schema s = demo_schema();
  s.add_preset("tiny", "description = \"tiny\"\nsample.width = 0.001\n");
  CHECK(config::resolve(s, {.preset = "tiny"}).get<double>("sample.width") == 0.001);
  CHECK(list_presets(s, {}).back().description == "tiny");
  // Not text, or not one line: an error naming the key and the preset.
  spit(d / "n.toml", "[preset.small]\ndescription = 3\n");
  spit(d / "m.toml", "[preset.small]\ndescription = \"two\\nlines\"\n");
  for (const char* f : {"n.toml", "m.toml"}) {
    CAPTURE(f);
    const auto e = catch_config_error(
        [&] { config::resolve(demo_schema(), {.preset = "small", .file = d / f}); });
    message_has(e, {"'description'", "preset 'small'", f});
    CHECK_THROWS_AS(list_presets(demo_schema(), {.file = d / f}), config_error);
  }
  // Outside a preset it is no key, and no schema may declare it.
  spit(d / "top.toml", "description = \"x\"\n");
  CHECK_THROWS_AS(config::resolve(demo_schema(), {.file = d / "top.toml"}), config_error);
  CHECK_THROWS_AS(schema().string("description", "", "x"), std::invalid_argument);
  CHECK_NOTHROW(schema().string("case.description", "", "x"));
}

TEST_CASE("config: an unknown preset lists the file's presets and the registered ones") {
  scratch_dir d;
  spit(d / "c.toml", "[preset.mine]\nrun.seed = 3\n");
  const auto e = catch_config_error(
      [&] { config::resolve(demo_schema(), {.preset = "slow", .file = d / "c.toml"}); });
  message_has(e, {"unknown preset 'slow' (not in file",
                  "c.toml' either); known presets: mine, quick"});
}
