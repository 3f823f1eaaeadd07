// The logger: stderr only, a progress line that rewrites itself on a terminal.
#include "wcbsmpm/log.hpp"

#include <cstdio>
#include <unistd.h>

namespace wcbsmpm::log {
namespace {
bool quiet_ = false;
bool open_progress_ = false;
bool terminal() { return isatty(fileno(stderr)) != 0; }
}  // namespace

void set_quiet(bool quiet) { quiet_ = quiet; }
bool quiet() { return quiet_; }

void info(std::string_view message) {
  if (quiet_) return;
  end_progress();
  std::fprintf(stderr, "%.*s\n", static_cast<int>(message.size()), message.data());
}

void warn(std::string_view message) {
  end_progress();
  std::fprintf(stderr, "warning: %.*s\n", static_cast<int>(message.size()), message.data());
}

void progress(std::string_view message) {
  if (quiet_) return;
  if (terminal()) {
    std::fprintf(stderr, "\r%.*s\033[K", static_cast<int>(message.size()), message.data());
    open_progress_ = true;
  } else {
    std::fprintf(stderr, "%.*s\n", static_cast<int>(message.size()), message.data());
  }
  std::fflush(stderr);
}

void end_progress() {
  if (open_progress_) std::fputc('\n', stderr);
  open_progress_ = false;
}

}  // namespace wcbsmpm::log
