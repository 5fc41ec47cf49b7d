// A virtual X display for offscreen rendering: VTK needs a display even to draw into a file. When
// DISPLAY is unset, Xvfb (installed by scripts/bootstrap) is started on a free display number it
// picks itself (-displayfd), DISPLAY is pointed at it, and it is stopped when this goes out of scope.
#pragma once

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "blockplan/error.hpp"

namespace blockplan::cli {

class VirtualDisplay {
 public:
  /// Starts Xvfb with a screen of at least width × height pixels unless a display is set already.
  VirtualDisplay(int width, int height) {
    const char* display = std::getenv("DISPLAY");
    if (display && *display) return;
    int ready[2];
    BP_CHECK(pipe(ready) == 0, internal, "cannot create a pipe for Xvfb");
    const std::string screen =
        std::to_string(std::max(width, 1280)) + "x" + std::to_string(std::max(height, 1024)) + "x24";
    pid_ = fork();
    BP_CHECK(pid_ >= 0, internal, "cannot start Xvfb (fork failed)");
    if (pid_ == 0) {
      close(ready[0]);
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // no orphaned server if blockplan dies
      const std::string fd = std::to_string(ready[1]);
      // quiet: Xvfb reports harmless font and keyboard warnings on stderr
      if (FILE* null = std::fopen("/dev/null", "w")) dup2(fileno(null), 2);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(), "-nolisten", "tcp", nullptr);
      _exit(127);
    }
    close(ready[1]);
    std::string number;
    char c;
    while (read(ready[0], &c, 1) == 1 && c != '\n') number += c;
    close(ready[0]);
    if (number.empty()) {
      stop();
      BP_FAIL(internal,
              "no display to render with and Xvfb did not start (scripts/bootstrap installs it: "
              "apt-get install xvfb xauth)");
    }
    setenv("DISPLAY", (":" + number).c_str(), 1);
  }
  ~VirtualDisplay() { stop(); }
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;

 private:
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    unsetenv("DISPLAY");
  }
  pid_t pid_ = -1;
};

}  // namespace blockplan::cli
