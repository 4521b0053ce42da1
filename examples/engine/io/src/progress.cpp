// Rate-limited progress line: in place on a terminal, occasional plain lines otherwise.
#include "io/progress.hpp"

#include <chrono>
#include <cmath>

#include <unistd.h>

namespace rptdem::io {

progress::progress() : progress(options{}) {}

progress::progress(options o) : opt_(std::move(o)) {
  if (!opt_.stream) opt_.quiet = true;
  switch (opt_.style) {
    case mode::tty: tty_ = true; break;
    case mode::plain: tty_ = false; break;
    case mode::automatic: tty_ = opt_.stream && ::isatty(::fileno(opt_.stream)) == 1; break;
  }
}

double progress::now() const {
  if (opt_.clock) return opt_.clock();
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string progress::format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto total = static_cast<long long>(std::llround(s));
  const long long d = total / 86400, h = (total / 3600) % 24, m = (total / 60) % 60, sec = total % 60;
  char buf[64];
  if (total >= 100 * 3600)
    std::snprintf(buf, sizeof buf, "%lldd %lld:%02lld:%02lld", d, h, m, sec);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, m, sec);
  return buf;
}

std::string progress::format(const progress_status& s, double steps_per_s, double eta_s) {
  std::string line = s.stage.empty() ? std::string("run") : s.stage;
  char buf[64];
  if (std::isfinite(s.fraction)) {
    std::snprintf(buf, sizeof buf, "  %5.1f%%", 100.0 * s.fraction);
    line += buf;
  }
  if (std::isfinite(s.strain)) {
    std::snprintf(buf, sizeof buf, "  strain %.4g%%", 100.0 * s.strain);
    line += buf;
  }
  if (s.broken_bonds >= 0) line += "  broken " + std::to_string(s.broken_bonds);
  if (s.step > 0) line += "  step " + std::to_string(s.step);
  if (std::isfinite(steps_per_s)) {
    std::snprintf(buf, sizeof buf, "  %.3g steps/s", steps_per_s);
    line += buf;
  }
  if (std::isfinite(eta_s)) line += "  ETA " + format_duration(eta_s);
  return line;
}

void progress::print(const progress_status& s, bool final_line) {
  const double t = now();
  const double dt = t - last_t_;
  // No steps since the last print (a stage's first line, a run's last): the rate stands.
  if (dt > 0 && s.step > last_step_) rate_ = static_cast<double>(s.step - last_step_) / dt;
  last_t_ = t;
  last_step_ = s.step;
  double eta = std::numeric_limits<double>::quiet_NaN();
  // Extrapolate only after some time in the stage and 1 % of it: at its first print the
  // elapsed time is ~0 and the ETA would read 0:00:00; in a creep stage's load step, which
  // takes seconds of wall time but hardly any of the stage's lab time, it would read days.
  const double in_stage = t - stage_t0_;
  if (std::isfinite(s.fraction) && s.fraction >= 0.01 && s.fraction <= 1 && !final_line &&
      in_stage >= 0.5)
    eta = in_stage * (1 - s.fraction) / s.fraction;
  std::string line = format(s, rate_, eta);
  if (tty_) {
    const std::size_t len = line.size();
    if (len < last_len_) line.append(last_len_ - len, ' ');  // wipe the longer previous line
    last_len_ = len;
    std::fprintf(opt_.stream, "\r%s%s", line.c_str(), final_line ? "\n" : "");
    line_open_ = !final_line;
    if (final_line) last_len_ = 0;
  } else {
    std::fprintf(opt_.stream, "%s\n", line.c_str());
  }
  std::fflush(opt_.stream);
}

void progress::update(const progress_status& s) {
  if (opt_.quiet) return;
  const double t = now();
  bool force = false;
  if (!started_ || s.stage != stage_) {
    if (!started_) {
      last_t_ = t;
      last_step_ = s.step;
    }
    started_ = true;
    stage_ = s.stage;
    stage_t0_ = t;
    force = true;
  }
  const double interval = tty_ ? opt_.tty_interval_s : opt_.plain_interval_s;
  if (!force && t - last_t_ < interval) return;
  print(s, false);
}

void progress::finish(const progress_status& s) {
  if (opt_.quiet) return;
  // A log already holds this stage at this step (an update() just printed it).
  if (!tty_ && started_ && s.stage == stage_ && s.step == last_step_) return;
  if (!started_ || s.stage != stage_) {
    if (!started_) {
      last_t_ = now();
      last_step_ = s.step;
    }
    started_ = true;
    stage_ = s.stage;
    stage_t0_ = now();
  }
  print(s, true);
}

void progress::message(std::string_view text) {
  if (opt_.quiet) return;
  if (tty_ && line_open_) {
    std::fprintf(opt_.stream, "\r%s\r", std::string(last_len_, ' ').c_str());
    line_open_ = false;
    last_len_ = 0;
  }
  std::fprintf(opt_.stream, "%.*s\n", static_cast<int>(text.size()), text.data());
  std::fflush(opt_.stream);
}

}  // namespace rptdem::io
