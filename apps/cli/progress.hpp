// What a command says besides its results. Progress of a long command on stderr: `--progress auto`
// (the default) rewrites one line in place when stderr is a terminal and prints nothing otherwise;
// `always` writes plain lines (for logs and job schedulers: at each stage, then at most once a
// second); `never` is silent. `--quiet` is for scripts: errors only — no report on stdout, no
// warnings, no progress unless --progress is given as well; the files asked for are still written.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "blockplan/progress.hpp"

namespace blockplan::cli {

struct ReportOptions {
  std::string progress = "auto";  ///< auto | always | never
  bool progress_given = false;    ///< --progress on the command line (it outranks --quiet)
  bool quiet = false;
  bool verbose = false;  ///< every warning, and the timings and diagnostics of a report
};
/// --progress MODE, --quiet/-q and --verbose/-v; --quiet silences the warnings of the whole run,
/// --verbose prints every one.
void add_report_options(CLI::App& app, ReportOptions& options);

class ProgressPrinter {
 public:
  /// `command` leads every line ("blockplan plan: …"); lines go to `out` (a benchmark measures the
  /// printer's cost on a stream of its own).
  ProgressPrinter(const std::string& command, const ReportOptions& options, std::ostream& out = std::cerr);
  ~ProgressPrinter();
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  /// A sink that draws on this printer (which must outlive it); null when the printer is off.
  ProgressSink sink();
  void report(const ProgressEvent& event);
  /// A (done, total) callback that reports `stage` counted in `unit`; null when the printer is off.
  std::function<void(std::size_t, std::size_t)> counter(const std::string& stage, const std::string& unit);
  /// The last line: what the command found, after the elapsed time.
  void finish(const std::string& summary);
  /// Erases the line being rewritten, if any, so that a warning or error printed next starts a
  /// line of its own; the next report draws it again. Called by the CLI's diagnostics.
  static void make_room();

 private:
  using Clock = std::chrono::steady_clock;
  bool due(Clock::time_point now) const;  ///< whether enough time has passed since the last line
  void draw(const std::string& text);

  std::string command_;
  std::ostream& out_;
  enum class Mode { off, in_place, lines } mode_ = Mode::off;
  Clock::time_point start_ = Clock::now(), stage_start_ = start_, last_draw_{};
  std::string stage_;
  bool line_open_ = false;
  static ProgressPrinter* active_;  // the printer with a line open on the terminal
};

}  // namespace blockplan::cli
