// io/run_folder.hpp: the output folder (`--out DIR`) of one run, claimed before anything is
// written into it and marked with the run's state, so that a folder never mixes two runs
// and a finished run is never replaced without a word.
//
//     DIR/run_state   first line: running | stopped | failed | finished; second: the program
//
// Claiming DIR (the constructor), after the configuration (and, on a restart, the
// checkpoint) is validated:
//   * DIR absent or holding no run: DIR is created.
//   * A fresh run into a DIR that holds a run (a run_state, or for folders written before
//     there was one, summary.json, history.csv, config.toml or restart.ckpt): refused,
//     naming its state, unless `force`, which moves the old DIR as a whole to DIR.previous
//     (an older DIR.previous is removed first, if it holds a run; else the move is refused).
//   * A restart (--restart): DIR must hold an unfinished run (stopped, failed, or killed
//     while running) whose config.toml has the same resolved values as this run's
//     (checkpoint.* keys aside), or no run; `force` lets it continue a finished run.
//   * A run in progress holds a lock on DIR/run_state: a second run into DIR is refused,
//     with or without `force`.
// The state is "running" from the claim, "stopped" or "finished" when the program says so,
// and "failed" if the folder is released without either (an error ended the run).
#pragma once

#include "io/config.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rptdem::io {

enum class run_state { running, stopped, failed, finished };

/// "running", "stopped", "failed", "finished".
const char* to_string(run_state s) noexcept;

class run_folder {
 public:
  /// Claims `dir` for `program`'s run of `cfg` (see above); throws io_error naming the folder,
  /// what it holds and how to go on. `ignore` are the key prefixes a restart does not
  /// compare (keys that do not change results).
  run_folder(std::filesystem::path dir, const config& cfg, std::string program, bool restart,
             bool force, std::vector<std::string> ignore = {"checkpoint."});
  ~run_folder();
  run_folder(const run_folder&) = delete;
  run_folder& operator=(const run_folder&) = delete;

  /// Records the run's state (written in place and synced: a reader sees the last one).
  void mark(run_state s);
  run_state state() const noexcept { return state_; }
  const std::filesystem::path& dir() const noexcept { return dir_; }

  /// The state file of a folder, DIR/run_state.
  static std::filesystem::path state_file(const std::filesystem::path& dir);

 private:
  std::filesystem::path dir_;
  std::string program_;
  run_state state_ = run_state::running;
  int fd_ = -1;  ///< DIR/run_state, locked while the run lasts
};

}  // namespace rptdem::io
