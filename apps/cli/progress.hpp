// Progress of a long command on stderr: `--progress auto` (the default) rewrites one line in place
// when stderr is a terminal and prints nothing otherwise; `always` writes plain lines (for logs and
// job schedulers: at each stage, then at most once a second); `never` is silent.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <string>

#include "blockplan/progress.hpp"

namespace blockplan::cli {

struct ProgressOptions {
  std::string mode = "auto";  ///< auto | always | never
};
void add_progress_option(CLI::App& app, ProgressOptions& options);

class ProgressPrinter {
 public:
  /// `command` leads every line ("blockplan plan: …").
  ProgressPrinter(const std::string& command, const ProgressOptions& options);
  ~ProgressPrinter();
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  /// A sink that draws on this printer (which must outlive it); null when the printer is off.
  ProgressSink sink();
  void report(const ProgressEvent& event);
  /// The last line: what the command found, after the elapsed time.
  void finish(const std::string& summary);
  /// Erases the line being rewritten, if any, so that a warning or error printed next starts a
  /// line of its own; the next report draws it again. Called by the CLI's diagnostics.
  static void make_room();

 private:
  using Clock = std::chrono::steady_clock;
  void draw(const std::string& text, bool force);

  std::string command_;
  enum class Mode { off, in_place, lines } mode_ = Mode::off;
  Clock::time_point start_ = Clock::now(), stage_start_ = start_, last_draw_{};
  std::string stage_;
  bool line_open_ = false;
  static ProgressPrinter* active_;  // the printer with a line open on the terminal
};

}  // namespace blockplan::cli
