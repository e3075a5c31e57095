// A progress line on stderr for long batch work: count, rate and time left. Redrawn in place on
// a terminal; on a pipe or file, one line per tenth of the work so logs stay short.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace reebdex {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t total);
  void advance(std::size_t done);  // `done` items finished so far
  void finish();

 private:
  void draw(std::size_t done);

  std::string label_;
  std::size_t total_;
  bool terminal_;
  std::size_t last_tenth_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace reebdex
