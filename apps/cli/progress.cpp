#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "command.hpp"

namespace blockplan::cli {

void add_report_options(CLI::App& app, ReportOptions& options) {
  app.add_option_function<std::string>(
         "--progress",
         [&options](const std::string& mode) {
           options.progress = mode;
           options.progress_given = true;
         },
         "stage lines on stderr: auto (rewritten in place on a terminal, none otherwise; default), "
         "always (plain lines, for logs), never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  app.add_flag_callback(
      "--quiet,-q",
      [&options] {
        options.quiet = true;
        set_warning_display(WarningDisplay::none);
      },
      "errors only: no report on stdout, no warnings, no progress (unless --progress is given); files asked for are "
      "still written");
  app.add_flag_callback(
         "--verbose,-v",
         [&options] {
           options.verbose = true;
           set_warning_display(WarningDisplay::full);
         },
         "every warning in full (by default one line counts them), and the report's timings and sweep counts")
      ->excludes("--quiet");
}

ProgressPrinter::ProgressPrinter(const std::string& command, const ReportOptions& options, std::ostream& out)
    : command_(command), out_(out) {
  if (options.quiet && !options.progress_given) return;
  if (options.progress == "always") mode_ = Mode::lines;
  else if (options.progress == "auto" && &out == &std::cerr && isatty(STDERR_FILENO)) mode_ = Mode::in_place;
}

ProgressPrinter* ProgressPrinter::active_ = nullptr;

ProgressPrinter::~ProgressPrinter() {
  make_room();  // an error may follow
  if (active_ == this) active_ = nullptr;
}

void ProgressPrinter::make_room() {
  if (!active_ || !active_->line_open_) return;
  active_->out_ << "\r\033[K" << std::flush;
  active_->line_open_ = false;
  active_->last_draw_ = {};
}

ProgressSink ProgressPrinter::sink() {
  if (mode_ == Mode::off) return {};
  return [this](const ProgressEvent& event) { report(event); };
}

std::function<void(std::size_t, std::size_t)> ProgressPrinter::counter(const std::string& stage,
                                                                       const std::string& unit) {
  if (mode_ == Mode::off) return {};
  return [this, stage, unit](std::size_t done, std::size_t total) { report({stage, done, total, unit}); };
}

namespace {

std::string seconds_text(double s) {
  char text[32];
  if (s < 60) std::snprintf(text, sizeof text, "%.1f s", s);
  else std::snprintf(text, sizeof text, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return text;
}

}  // namespace

void ProgressPrinter::report(const ProgressEvent& event) {
  if (mode_ == Mode::off) return;
  const auto now = Clock::now();
  const bool new_stage = event.stage != stage_;
  if (new_stage) {
    stage_ = event.stage;
    stage_start_ = now;
  }
  // a stage's first and last lines always show; between them, a line is built only when one is due
  const bool force = new_stage || (event.total > 0 && event.done == event.total);
  if (!force && !due(now)) return;
  std::string text = command_ + ": " + event.stage;
  if (event.total > 0) text += " " + std::to_string(event.done) + "/" + std::to_string(event.total);
  if (event.total > 0 && !event.unit.empty()) text += " " + event.unit;
  if (!event.detail.empty()) text += " — " + event.detail;
  text += ", " + seconds_text(std::chrono::duration<double>(now - start_).count());
  // the estimate assumes the rest of the stage goes as its start did; too early to say below 5 %
  const double stage_seconds = std::chrono::duration<double>(now - stage_start_).count();
  if (event.total > 0 && event.done * 20 >= event.total && event.done < event.total && stage_seconds > 1)
    text += " (about " + seconds_text(stage_seconds * static_cast<double>(event.total - event.done) / event.done) +
            " left)";
  draw(text);
}

void ProgressPrinter::finish(const std::string& summary) {
  if (mode_ == Mode::off) return;
  draw(command_ + ": done in " + seconds_text(std::chrono::duration<double>(Clock::now() - start_).count()) +
       (summary.empty() ? "" : ": " + summary));
  if (line_open_) out_ << "\n" << std::flush;
  line_open_ = false;
  if (active_ == this) active_ = nullptr;
}

bool ProgressPrinter::due(Clock::time_point now) const {
  const auto gap = mode_ == Mode::lines ? std::chrono::milliseconds(1000) : std::chrono::milliseconds(50);
  return now - last_draw_ >= gap;
}

void ProgressPrinter::draw(const std::string& text) {
  last_draw_ = Clock::now();
  if (mode_ == Mode::lines) {
    out_ << text << "\n" << std::flush;
  } else {
    out_ << "\r\033[K" << text << std::flush;  // back to the start of the line, clear it
    line_open_ = true;
    active_ = this;
  }
}

}  // namespace blockplan::cli
