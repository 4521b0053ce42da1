// Claiming an output folder and recording the run's state (see run_folder.hpp).
#include "io/run_folder.hpp"

#include "io/errors.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace rptdem::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* state_name = "run_state";
/// What a folder written before run_state existed holds, summary.json (finished) first.
constexpr std::array<const char*, 4> run_files = {"summary.json", "history.csv", "config.toml",
                                                  "restart.ckpt"};

/// What a folder holds: no run (""), or a run and its state word.
std::string state_in(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return {};
  if (!fs::is_directory(dir, ec))
    throw io_error("rptdem: output directory '" + dir.string() + "' exists and is not a directory");
  if (fs::exists(run_folder::state_file(dir), ec)) {
    std::ifstream in(run_folder::state_file(dir));
    std::string word;
    in >> word;
    return word.empty() ? "unknown" : word;
  }
  for (const char* f : run_files)
    if (fs::exists(dir / f, ec)) return f == run_files[0] ? "finished" : "unfinished";
  return {};
}

/// Refuses a folder whose state file another process holds locked (a run in progress).
void refuse_if_in_use(const fs::path& dir) {
  const int fd = ::open(run_folder::state_file(dir).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  const bool busy = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  if (busy)
    throw io_error("rptdem: output directory '" + dir.string() +
                   "' is in use by a run in progress; wait for it or choose another --out");
}

/// DIR with any trailing separator dropped, so that DIR.previous is a sibling.
fs::path normal(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  if (!d.has_filename() && d.has_parent_path()) d = d.parent_path();
  return d;
}

/// Moves a fresh run's predecessor aside as a whole: DIR -> DIR.previous.
void move_aside(const fs::path& dir) {
  fs::path prev = dir;
  prev += ".previous";
  std::error_code ec;
  if (fs::exists(prev, ec)) {
    if (state_in(prev).empty())
      throw io_error("rptdem: cannot move the run in '" + dir.string() + "' aside: '" +
                     prev.string() + "' exists and holds no run; remove it or choose another --out");
    refuse_if_in_use(prev);
    fs::remove_all(prev, ec);
    if (ec)
      throw io_error("rptdem: cannot remove '" + prev.string() + "': " + ec.message());
  }
  fs::rename(dir, prev, ec);
  if (ec)
    throw io_error("rptdem: cannot move '" + dir.string() + "' to '" + prev.string() +
                   "': " + ec.message());
}

/// The refusal of a fresh run into a folder that holds one.
[[noreturn]] void refuse_fresh(const fs::path& dir, const std::string& state) {
  const std::string what = state == "finished"                         ? "a finished run"
                           : state == "unfinished" || state == "unknown" ? "an earlier run's output"
                                                                         : "an unfinished run (" + state + ")";
  std::error_code ec;
  const fs::path ckpt = dir / "restart.ckpt";
  const std::string resume = state != "finished" && fs::exists(ckpt, ec)
                                 ? ", resume it with --restart " + ckpt.string() + ","
                                 : "";
  throw io_error("rptdem: output directory '" + dir.string() + "' holds " + what +
                 "; choose another --out" + resume + " or give --force to move it to '" +
                 dir.string() + ".previous'");
}

/// A restart continues the folder's own run: unfinished, and of the same configuration.
void check_restart(const fs::path& dir, const std::string& state, const config& cfg,
                   bool force, const std::vector<std::string>& ignore) {
  const std::string d = "'" + dir.string() + "'";
  if (state == "finished" && !force)
    throw io_error("rptdem: output directory " + d + " holds a finished run; --restart "
                   "continues an unfinished one (give --force to continue it anyway)");
  const fs::path toml = dir / "config.toml";
  std::error_code ec;
  if (!fs::exists(toml, ec)) return;
  config there(cfg.keys());
  try {
    there.apply_file(toml);
  } catch (const config_error& e) {
    throw io_error("rptdem: output directory " + d + " holds a run this program cannot " +
                   "continue: its config.toml is refused (" + e.what() + ")");
  }
  if (const std::string diff = config_difference(there, cfg, ignore); !diff.empty())
    throw io_error("rptdem: output directory " + d + " holds a run of another configuration (" +
                   diff + "); restart into the folder the checkpoint came from");
}

}  // namespace

const char* to_string(run_state s) noexcept {
  switch (s) {
    case run_state::running: return "running";
    case run_state::stopped: return "stopped";
    case run_state::failed: return "failed";
    case run_state::finished: return "finished";
  }
  return "unknown";
}

fs::path run_folder::state_file(const fs::path& dir) { return dir / state_name; }

run_folder::run_folder(fs::path dir, const config& cfg, std::string program, bool restart,
                       bool force, std::vector<std::string> ignore)
    : dir_(normal(dir)), program_(std::move(program)) {
  const std::string state = state_in(dir_);
  if (!state.empty()) {
    refuse_if_in_use(dir_);
    if (restart) {
      check_restart(dir_, state, cfg, force, ignore);
    } else {
      if (!force) refuse_fresh(dir_, state);
      move_aside(dir_);
    }
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw io_error("rptdem: cannot create output directory '" + dir_.string() +
                   "': " + (ec ? ec.message() : std::string("not a directory")));
  fd_ = ::open(state_file(dir_).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw io_error("rptdem: cannot write '" + state_file(dir_).string() + "': " +
                   std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw io_error("rptdem: output directory '" + dir_.string() +
                   "' is in use by a run in progress; wait for it or choose another --out");
  }
  mark(run_state::running);
}

run_folder::~run_folder() {
  if (fd_ < 0) return;
  if (state_ == run_state::running) {
    try {
      mark(run_state::failed);
    } catch (...) {  // a destructor reports nothing; the state stays "running" (unfinished)
    }
  }
  ::close(fd_);
}

void run_folder::mark(run_state s) {
  const std::string text = std::string(to_string(s)) + "\n" + program_ + "\n";
  const bool ok = ::ftruncate(fd_, 0) == 0 &&
                  ::pwrite(fd_, text.data(), text.size(), 0) ==
                      static_cast<ssize_t>(text.size()) &&
                  ::fsync(fd_) == 0;
  if (!ok)
    throw io_error("rptdem: cannot write '" + state_file(dir_).string() + "': " +
                   std::strerror(errno));
  state_ = s;
}

}  // namespace rptdem::io
