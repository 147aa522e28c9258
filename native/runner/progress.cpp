#include "runner/progress.h"

#include <cstdio>
#include <unistd.h>

namespace hublab::cli {

Progress::Progress(std::string what, std::size_t total, bool enabled)
    : what_(std::move(what)), total_(total), enabled_(enabled && total > 0), tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void Progress::advance(std::size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const int decile = static_cast<int>(10 * done_ / total_);
  // The final line is finish()'s.
  if (done_ < total_ && (tty_ ? now - last_draw_ > std::chrono::milliseconds(200) : decile != last_decile_)) {
    last_draw_ = now;
    last_decile_ = decile;
    draw(false);
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (enabled_) draw(true);
}

void Progress::draw(bool final) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? done_ / seconds : 0.0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done_ / total_);
  std::string bar(static_cast<std::size_t>(filled), '=');
  bar.resize(kWidth, ' ');
  std::fprintf(stderr, "%s[%s] %zu/%zu %s %3.0f%%  %.1f/s  %s %.0fs%s", tty_ ? "\r" : "", bar.c_str(), done_, total_,
               what_.c_str(), 100.0 * done_ / total_, rate, final ? "took" : "ETA", final ? seconds : eta,
               (final || !tty_) ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace hublab::cli
