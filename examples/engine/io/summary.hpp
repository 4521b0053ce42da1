// io/summary.hpp: summary.json, the run's scalar results (peak stress, creep stage
// durations, failure time, crack counts, wall time, ...) for scripts and reviewers.
//
//     nlohmann::json s;
//     s["peak_stress_Pa"] = 1.02e8;
//     s["config"] = rptdem::io::to_json(cfg);
//     rptdem::io::write_summary(out.summary_json, s);
#pragma once

#include "io/config.hpp"
#include "io/errors.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace rptdem::io {

/// Writes `j` pretty-printed (2-space indent, trailing newline) and atomically.
/// Note: JSON has no NaN/inf; nlohmann writes them as null. Throws io_error.
void write_summary(const std::filesystem::path& file, const nlohmann::json& j);

/// A run's summary: `j` with the closing keys every driver writes (wall_time_s [s], threads,
/// the resolved config as "config"), written to `file` (write_summary).
void write_run_summary(const std::filesystem::path& file, nlohmann::json j, double wall_time_s,
                       int threads, const config& cfg);

/// Reads a JSON file back. io_error naming the file on a read or parse error.
nlohmann::json read_summary(const std::filesystem::path& file);

/// The resolved config as a JSON object nested by tables ({"sample": {"width": 0.05}}).
nlohmann::json to_json(const config& c);

}  // namespace rptdem::io
