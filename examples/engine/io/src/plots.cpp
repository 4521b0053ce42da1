// PNG figures through an external gnuplot; failures become a warning, never an exception.
#include "io/plots.hpp"

#include "io/files.hpp"
#include "io/history.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace rptdem::io {

namespace fs = std::filesystem;

namespace {

// Runs argv[0] with stdout and stderr sent to `log` ("/dev/null" allowed); returns the exit
// status, or -1 with `why` set if it could not be started or was killed.
int run(const std::vector<std::string>& args, const std::string& log, std::string& why) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    why = "cannot run '" + args[0] + "': " + std::strerror(rc);
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      why = "waitpid failed for '" + args[0] + "'";
      return -1;
    }
  }
  if (!WIFEXITED(status)) {
    why = "'" + args[0] + "' was killed by a signal";
    return -1;
  }
  if (WEXITSTATUS(status) == 127) {  // exec failed in the child (older libcs report it so)
    why = "cannot run '" + args[0] + "' (not found?)";
    return -1;
  }
  return WEXITSTATUS(status);
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  static constexpr unsigned char png_sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return in.gcount() == 8 && std::memcmp(sig, png_sig, 8) == 0;
}

std::string script(const plot_spec& s, const std::vector<std::size_t>& ycols, std::size_t xcol) {
  std::string g = gnuplot_terminal(s.width, s.height);
  g += "set output " + gnuplot_quote(s.png.string()) + "\n";
  g += "set datafile separator comma\n";
  if (!s.title.empty()) g += "set title " + gnuplot_quote(s.title) + "\n";
  g += "set xlabel " + gnuplot_quote(s.x_label.empty() ? s.x_column : s.x_label) + "\n";
  if (!s.y_label.empty()) g += "set ylabel " + gnuplot_quote(s.y_label) + "\n";
  g += "set grid\nset key tmargin center horizontal\n";  // above the graph: never over curves

  if (s.log_y) g += "set logscale y\n";
  for (std::size_t i = 0; i < s.vlines.size(); ++i) {
    const std::string x = format_double(s.vlines[i] * s.x_scale);
    g += "set arrow from " + x + ", graph 0 to " + x +
         ", graph 1 nohead dashtype 2 linecolor rgb 'gray50'\n";
    if (i < s.vline_labels.size() && !s.vline_labels[i].empty())
      g += "set label " + gnuplot_quote(s.vline_labels[i]) + " at " + x +
           ", graph 0.97 left offset character 0.3,0 textcolor rgb 'gray30'\n";
  }
  g += "plot ";
  for (std::size_t i = 0; i < ycols.size(); ++i) {
    const auto& y = s.y[i];
    g += (i ? ", \\\n     " : "") + (i ? std::string("''") : gnuplot_quote(s.csv.string())) +
         " skip 1 using (column(" + std::to_string(xcol + 1) + ")*" + format_double(s.x_scale) +
         "):(column(" + std::to_string(ycols[i] + 1) + ")*" + format_double(s.y_scale) + ")" +
         (s.points ? " with points pointtype 7 pointsize 0.5" : " with lines linewidth 2") +
         " title " + gnuplot_quote(y.label.empty() ? y.column : y.label);
  }
  return g + "\n";
}

// Writes the script beside the PNG, runs gnuplot on it and checks what it made.
plot_result run_script(const std::string& text, const fs::path& png, const plot_options& o) {
  fs::path gp = png;
  gp.replace_extension(".gp");
  fs::path log = png;
  log += ".log";
  try {
    write_text_file(gp, text);
  } catch (const std::exception& e) {
    return {false, e.what()};
  }
  std::error_code ec;
  fs::remove(png, ec);  // a stale PNG must not pass for a new one
  std::string why;
  const int status = run({o.gnuplot, gp.string()}, log.string(), why);
  if (status < 0) return {false, why};
  if (status != 0)
    return {false, "gnuplot exited with status " + std::to_string(status) + " (see '" + log.string() + "')"};
  if (!is_png(png)) return {false, "gnuplot made no PNG at '" + png.string() + "' (see '" + log.string() + "')"};
  fs::remove(log, ec);
  return {true, ""};
}

plot_result plot_impl(const plot_spec& s, const plot_options& o) {
  if (s.y.empty()) return {false, "no y columns given"};
  std::vector<std::string> cols;
  try {
    cols = read_history_columns(s.csv);
  } catch (const std::exception& e) {
    return {false, e.what()};
  }
  auto index = [&](const std::string& name, std::size_t& at) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    at = static_cast<std::size_t>(it - cols.begin());
    return it != cols.end();
  };
  std::size_t xcol = 0;
  if (!index(s.x_column, xcol)) return {false, "CSV '" + s.csv.string() + "' has no column '" + s.x_column + "'"};
  std::vector<std::size_t> ycols(s.y.size());
  for (std::size_t i = 0; i < s.y.size(); ++i)
    if (!index(s.y[i].column, ycols[i]))
      return {false, "CSV '" + s.csv.string() + "' has no column '" + s.y[i].column + "'"};

  return run_script(script(s, ycols, xcol), s.png, o);
}

// Never throws; prints the warning when asked.
template <class F>
plot_result guarded(const fs::path& png, const plot_options& options, F&& make) noexcept {
  plot_result r;
  try {
    r = make();
  } catch (const std::exception& e) {
    r = {false, e.what()};
  } catch (...) {
    r = {false, "unknown error"};
  }
  if (!r.ok && options.warn)
    std::fprintf(stderr, "rptdem: warning: no plot '%s': %s\n", png.string().c_str(),
                 r.message.c_str());
  return r;
}

}  // namespace

std::string gnuplot_quote(std::string_view s) {
  // Single quotes: no escapes except '' for a quote; kept on one line.
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string gnuplot_lines(std::string_view s) {
  std::string out;
  for (std::size_t at = 0;;) {
    const auto nl = s.find('\n', at);
    out += gnuplot_quote(s.substr(at, nl == std::string_view::npos ? nl : nl - at));
    if (nl == std::string_view::npos) return out;
    out += ".\"\\n\".";
    at = nl + 1;
  }
}

std::string gnuplot_terminal(int width, int height, bool enhanced, int font_size) {
  const std::string size = std::to_string(width) + "," + std::to_string(height);
  const std::string text = enhanced ? " enhanced" : " noenhanced";
  // pngcairo looks better; plain png (libgd) is the fallback some builds only have.
  return "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
         "  set terminal pngcairo size " + size + text + " font '," + std::to_string(font_size) + "'\n"
         "} else {\n"
         "  set terminal png size " + size + text + "\n"
         "}\n";
}

plot_result plot_png(const plot_spec& spec, const plot_options& options) noexcept {
  return guarded(spec.png, options, [&] { return plot_impl(spec, options); });
}

plot_result run_gnuplot(const std::string& script, const fs::path& png,
                        const plot_options& options) noexcept {
  return guarded(png, options, [&] { return run_script(script, png, options); });
}

bool gnuplot_available(const std::string& gnuplot) noexcept {
  try {
    std::string why;
    return run({gnuplot, "--version"}, "/dev/null", why) == 0;
  } catch (...) {
    return false;
  }
}

}  // namespace rptdem::io
