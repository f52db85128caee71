#include "dynobs/app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace dynobs::app {

Progress::Progress(std::string label, double total, bool enabled)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1.0),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double done, const std::string& detail) {
  if (!enabled_) return;
  const double frac = done / total_;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    std::fprintf(stderr, "\r%s %5.1f%%  %s   ", label_.c_str(), 100.0 * frac, detail.c_str());
  } else {
    const int decile = static_cast<int>(frac * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s %3d%%  %s\n", label_.c_str(), decile * 10, detail.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish(const std::string& summary) {
  if (!enabled_) return;
  std::fprintf(stderr, "%s%s done in %.1f s%s%s\n", tty_ ? "\r" : "", label_.c_str(), elapsed(),
               summary.empty() ? "" : ": ", summary.c_str());
}

}  // namespace dynobs::app
