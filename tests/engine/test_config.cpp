// The driver's configuration: an unknown key, a wrong type or a bad value is an error that
// names the key (io::config_error), for files, presets and --set overrides alike.
#include <doctest/doctest.h>

#if defined(RPTDEM_ENGINE_HAVE_IO)
#include "drivers/driver_schema.hpp"
#include "io/errors.hpp"

#include <filesystem>
#include <fstream>
#include <string>

using namespace rptdem;

namespace {
std::string error_of(const io::config_sources& src, std::string* key = nullptr) {
  try {
    io::config::resolve(engine::driver_schema(), src);
  } catch (const io::config_error& e) {
    if (key) *key = e.key();
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("bad configs give errors naming the key") {
  std::string key;
  auto msg = error_of({"", "", {"sample.widht=0.02"}}, &key);
  CHECK(key == "sample.widht");
  CHECK(msg.find("sample.widht") != std::string::npos);

  msg = error_of({"", "", {"sample.width=\"wide\""}}, &key);
  CHECK(key == "sample.width");
  CHECK(msg.find("sample.width") != std::string::npos);

  msg = error_of({"", "", {"sample.porosity=1.5"}}, &key);
  CHECK(key == "sample.porosity");

  msg = error_of({"", "", {"rpt.material=granite"}}, &key);
  CHECK(key == "rpt.material");

  msg = error_of({"", "", {"load.stress=[1e6, -2e6]"}}, &key);
  CHECK(key == "load.stress");

  const auto file = std::filesystem::temp_directory_path() / "rptdem_engine_bad.toml";
  {
    std::ofstream f(file);
    f << "[lm]\nemod = -3.0\n";
  }
  msg = error_of({"", file, {}}, &key);
  CHECK(key == "lm.emod");
  CHECK(msg.find("rptdem_engine_bad.toml") != std::string::npos);
  std::filesystem::remove(file);

  CHECK_THROWS_AS(io::config::resolve(engine::driver_schema(), {"no_such_preset", "", {}}),
                  io::config_error);
  // The good path: the quick preset resolves, and --set wins over the preset.
  const auto c = io::config::resolve(engine::driver_schema(), {"quick", "", {"load.stage_steps=7"}});
  CHECK(c.get<double>("sample.width") == 0.004);
  CHECK(c.get<int>("load.stage_steps") == 7);
}
#endif
