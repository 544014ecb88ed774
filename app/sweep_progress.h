// Progress of a batch of runs on stderr (handy sweep, handy tracking-point): on a terminal one
// live line rewritten at most once a second, otherwise a line per 5 % of the runs.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>
#include <utility>

namespace handy::cli {

/// "12.3 s", "4 min 05 s", "1 h 02 min".
inline std::string Duration(double s) {
  char text[64];
  if (s < 60.0) {
    std::snprintf(text, sizeof text, "%.1f s", s);
  } else if (s < 3600.0) {
    const long t = static_cast<long>(s + 0.5);
    std::snprintf(text, sizeof text, "%ld min %02ld s", t / 60, t % 60);
  } else {
    const long t = static_cast<long>(s / 60.0 + 0.5);
    std::snprintf(text, sizeof text, "%ld h %02ld min", t / 60, t % 60);
  }
  return text;
}

/// Progress on stderr once the sweep has taken a second: on a terminal one live line
/// rewritten at most once a second (runs done / total, failed, runs per second, elapsed, time
/// left), otherwise a line per 5 % of the runs (at most one a second). Under mpirun, rank 0's
/// shows the whole sweep.
class SweepProgress {
 public:
  explicit SweepProgress(std::string name)
      : SweepProgress(std::move(name), stderr, ::isatty(::fileno(stderr)) != 0) {}
  /// Writing to `out`, as a terminal (live line) or not (tests/app/sweep_progress_test.cc).
  SweepProgress(std::string name, std::FILE* out, bool tty)
      : name_(std::move(name)), out_(out), tty_(tty) {}
  ~SweepProgress() {
    if (tty_ && shown_) std::fprintf(out_, "\n");
  }
  SweepProgress(const SweepProgress&) = delete;
  SweepProgress& operator=(const SweepProgress&) = delete;
  void Update(size_t done, size_t total, size_t failed, double elapsed) {
    const bool last = done == total;
    const size_t twentieth = done * 20 / total;  // 5 % steps
    // Nothing for a sweep done within a second; then at most a line a second (and, in a log,
    // only after another 5 %); the last line only once one was shown.
    if (last ? !shown_ : elapsed - last_print_ < 1.0) return;
    if (!tty_ && !last && twentieth <= last_twentieth_) return;
    last_print_ = elapsed;
    last_twentieth_ = twentieth;
    const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    const double percent = 100.0 * static_cast<double>(done) / static_cast<double>(total);
    const std::string when = last ? "done" : "about " + Duration(left) + " left";
    char line[320];
    if (tty_) {
      std::snprintf(line, sizeof line,
                    "sweep %s: %zu/%zu runs (%.0f%%), %zu failed, %.1f runs/s, %s elapsed, %s",
                    name_.c_str(), done, total, percent, failed,
                    elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0,
                    Duration(elapsed).c_str(), when.c_str());
      std::fprintf(out_, "\r\033[K%s", line);
      std::fflush(out_);
    } else {
      std::snprintf(line, sizeof line, "sweep %s: %zu/%zu runs (%.0f%%), %s elapsed, %s",
                    name_.c_str(), done, total, percent, Duration(elapsed).c_str(), when.c_str());
      std::fprintf(out_, "%s\n", line);
    }
    shown_ = true;
  }

 private:
  std::string name_;
  std::FILE* out_;
  bool tty_;
  bool shown_ = false;
  double last_print_ = 0.0;
  size_t last_twentieth_ = 0;
};

}  // namespace handy::cli
