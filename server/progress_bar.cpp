#include "server/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace reebdex {

ProgressBar::ProgressBar(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), terminal_(isatty(STDERR_FILENO) == 1) {}

void ProgressBar::advance(std::size_t done) {
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
    last_draw_ = now;
    draw(done);
    return;
  }
  const std::size_t tenth = total_ ? done * 10 / total_ : 10;
  if (tenth > last_tenth_) {
    last_tenth_ = tenth;
    draw(done);
  }
}

void ProgressBar::draw(std::size_t done) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? done / seconds : 0;
  const double left = rate > 0 ? (total_ - done) / rate : 0;
  constexpr int kWidth = 30;
  const int filled = total_ ? int(kWidth * done / total_) : kWidth;
  std::fprintf(stderr, "%s%s [%.*s%*s] %zu/%zu  %.1f/s  ETA %.0fs%s", terminal_ ? "\r" : "",
               label_.c_str(), filled, "##############################", kWidth - filled, "", done,
               total_, rate, left, terminal_ ? "" : "\n");
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (terminal_) {
    draw(total_);
    std::fputc('\n', stderr);
  } else if (last_tenth_ < 10) {
    draw(total_);
  }
}

}  // namespace reebdex
