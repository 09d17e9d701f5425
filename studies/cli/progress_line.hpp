#pragma once
// A live progress line on stderr, only when stderr is a terminal.
#include <string>

namespace raisc::cli {

class ProgressLine {
 public:
  ProgressLine();
  bool active() const { return tty_; }
  /// Redraws the line (carriage return, no newline).
  void show(const std::string& text);
  /// Ends the line so later output starts on a new one.
  void finish();

 private:
  bool tty_;
  std::size_t last_ = 0;
};

/// "12.3 s" / "4 min 05 s".
std::string format_seconds(double s);

}  // namespace raisc::cli
