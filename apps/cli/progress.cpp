#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace blockplan::cli {

void add_progress_option(CLI::App& app, ProgressOptions& options) {
  app.add_option("--progress", options.mode,
                 "stage lines on stderr: auto (rewritten in place on a terminal, none otherwise; default), "
                 "always (plain lines, for logs), never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
}

ProgressPrinter::ProgressPrinter(const std::string& command, const ProgressOptions& options)
    : command_("blockplan " + command) {
  if (options.mode == "always") mode_ = Mode::lines;
  else if (options.mode == "auto" && isatty(STDERR_FILENO)) mode_ = Mode::in_place;
}

ProgressPrinter* ProgressPrinter::active_ = nullptr;

ProgressPrinter::~ProgressPrinter() {
  make_room();  // an error may follow
  if (active_ == this) active_ = nullptr;
}

void ProgressPrinter::make_room() {
  if (!active_ || !active_->line_open_) return;
  std::cerr << "\r\033[K" << std::flush;
  active_->line_open_ = false;
  active_->last_draw_ = {};
}

ProgressSink ProgressPrinter::sink() {
  if (mode_ == Mode::off) return {};
  return [this](const ProgressEvent& event) { report(event); };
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
  std::string text = command_ + ": " + event.stage;
  if (event.total > 0) text += " " + std::to_string(event.done) + "/" + std::to_string(event.total) + " " + event.unit;
  text += ", " + seconds_text(std::chrono::duration<double>(now - start_).count());
  // the estimate assumes the rest of the stage goes as its start did; too early to say below 5 %
  const double stage_seconds = std::chrono::duration<double>(now - stage_start_).count();
  if (event.total > 0 && event.done * 20 >= event.total && event.done < event.total && stage_seconds > 1)
    text += " (about " + seconds_text(stage_seconds * static_cast<double>(event.total - event.done) / event.done) +
            " left)";
  draw(text, new_stage || (event.total > 0 && event.done == event.total));
}

void ProgressPrinter::finish(const std::string& summary) {
  if (mode_ == Mode::off) return;
  draw(command_ + ": done in " + seconds_text(std::chrono::duration<double>(Clock::now() - start_).count()) +
           (summary.empty() ? "" : ": " + summary),
       true);
  if (line_open_) std::cerr << "\n" << std::flush;
  line_open_ = false;
  if (active_ == this) active_ = nullptr;
}

void ProgressPrinter::draw(const std::string& text, bool force) {
  const auto now = Clock::now();
  const auto gap = mode_ == Mode::lines ? std::chrono::milliseconds(1000) : std::chrono::milliseconds(50);
  if (!force && now - last_draw_ < gap) return;
  last_draw_ = now;
  if (mode_ == Mode::lines) {
    std::cerr << text << "\n" << std::flush;
  } else {
    std::cerr << "\r\033[K" << text << std::flush;  // back to the start of the line, clear it
    line_open_ = true;
    active_ = this;
  }
}

}  // namespace blockplan::cli
