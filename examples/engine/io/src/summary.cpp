// summary.json writer/reader and the config as JSON.
#include "io/summary.hpp"

#include "io/files.hpp"

namespace rptdem::io {

void write_summary(const std::filesystem::path& file, const nlohmann::json& j) {
  // Invalid UTF-8 in a string must not lose the whole summary: replace it.
  write_text_file(file, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

void write_run_summary(const std::filesystem::path& file, nlohmann::json j, double wall_time_s,
                       int threads, const config& cfg) {
  j["wall_time_s"] = wall_time_s;
  j["threads"] = threads;
  j["config"] = to_json(cfg);
  write_summary(file, j);
}

nlohmann::json read_summary(const std::filesystem::path& file) {
  const std::string text = read_text_file(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw io_error("rptdem summary: cannot parse '" + file.string() + "': " + e.what());
  }
}

nlohmann::json to_json(const config& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& k : c.keys().keys()) {
    nlohmann::json::json_pointer ptr;
    std::string_view key = k.key;
    while (true) {
      const auto dot = key.find('.');
      ptr /= std::string(key.substr(0, dot));
      if (dot == std::string_view::npos) break;
      key.remove_prefix(dot + 1);
    }
    std::visit([&](const auto& v) { j[ptr] = v; }, c.raw(k.key));
  }
  return j;
}

}  // namespace rptdem::io
