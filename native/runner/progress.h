// A progress bar on stderr for long runs: done / total, rate and ETA. On a
// terminal it redraws one line at most five times a second; otherwise it
// prints a line at every tenth of the work, so logs stay short.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace hublab::cli {

class Progress {
 public:
  Progress(std::string what, std::size_t total, bool enabled);
  void advance(std::size_t n = 1);
  void finish();

 private:
  void draw(bool final);

  std::string what_;
  std::size_t total_, done_ = 0;
  bool enabled_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace hublab::cli
