// A progress line for long work, on stderr: redrawn in place on a terminal, a line every 10 %
// otherwise (so CI logs stay readable).
#pragma once

#include <chrono>
#include <string>

namespace dynobs::app {

class Progress {
 public:
  /// `label` starts the line; `total` is the amount of work (e.g. simulated seconds).
  Progress(std::string label, double total, bool enabled = true);
  /// Reports `done` of `total`; `detail` is appended (e.g. "frame 12").
  void update(double done, const std::string& detail = "");
  /// Ends the line with `summary`.
  void finish(const std::string& summary = "");
  /// Seconds since construction.
  double elapsed() const;

 private:
  std::string label_;
  double total_;
  bool enabled_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace dynobs::app
