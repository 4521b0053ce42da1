// summary.json, config as JSON, and the output directory layout.
#include "io/output.hpp"
#include "io/summary.hpp"

#include "test_support.hpp"

#include <cmath>

using namespace rptdem::io;
using io_test::scratch_dir;

TEST_CASE("summary: pretty JSON that reads back equal; NaN becomes null") {
  scratch_dir d;
  nlohmann::json j;
  j["peak_stress_Pa"] = 1.0e8 / 3.0;
  j["stages"] = {{{"ratio", 0.5}, {"duration_s", 12.0}}, {{"ratio", 0.6}, {"duration_s", 12.0}}};
  j["failed"] = false;
  j["failure_time_s"] = std::nan("");
  write_summary(d / "summary.json", j);
  const std::string text = io_test::slurp(d / "summary.json");
  CHECK(text.find("\n  \"failed\": false") != std::string::npos);  // 2-space indent
  CHECK(text.back() == '\n');
  const auto back = read_summary(d / "summary.json");
  CHECK(back["peak_stress_Pa"].get<double>() == 1.0e8 / 3.0);  // exact round trip
  CHECK(back["stages"][1]["ratio"] == 0.6);
  CHECK(back["failure_time_s"].is_null());
  io_test::spit(d / "bad.json", "{\"a\": ");
  CHECK_THROWS_AS(read_summary(d / "bad.json"), io_error);
}

TEST_CASE("summary: the config nests by table") {
  schema s;
  s.real("sample.width", 0.05, "m", "w");
  s.integer("run.seed", 3, "-", "seed");
  s.real_array("stages.ratio", {0.5, 0.6}, "-", "ratios");
  s.string("name", "ucmct", "case");
  const auto j = to_json(config(s));
  CHECK(j["sample"]["width"] == 0.05);
  CHECK(j["run"]["seed"] == 3);
  CHECK(j["stages"]["ratio"] == nlohmann::json::array({0.5, 0.6}));
  CHECK(j["name"] == "ucmct");
}

TEST_CASE("output layout: creates DIR, DIR/vtk, DIR/plots and names the files") {
  scratch_dir d;
  const output_layout out(d / "a" / "b");
  CHECK(std::filesystem::is_directory(d / "a" / "b" / "vtk"));
  CHECK(std::filesystem::is_directory(d / "a" / "b" / "plots"));
  CHECK(out.history_csv == d / "a" / "b" / "history.csv");
  CHECK(out.summary_json.filename() == "summary.json");
  CHECK(out.config_toml.filename() == "config.toml");
  io_test::spit(d / "file", "x");
  CHECK_THROWS_AS(output_layout(d / "file"), io_error);
}
