#include "studies/cli/progress_line.hpp"

#include <cstdio>
#include <unistd.h>

namespace raisc::cli {

ProgressLine::ProgressLine() : tty_(::isatty(STDERR_FILENO) == 1) {}

void ProgressLine::show(const std::string& text) {
  if (!tty_) return;
  std::string pad = last_ > text.size() ? std::string(last_ - text.size(), ' ') : "";
  std::fprintf(stderr, "\r%s%s", text.c_str(), pad.c_str());
  std::fflush(stderr);
  last_ = text.size();
}

void ProgressLine::finish() {
  if (tty_ && last_ > 0) std::fprintf(stderr, "\n");
  last_ = 0;
}

std::string format_seconds(double s) {
  char buf[32];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

}  // namespace raisc::cli
