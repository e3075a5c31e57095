// When an analysis gives up: a time limit and a "should stop" hook (the daemon's: the client has
// gone). The long loops of the pipeline check it every few thousand steps (every millisecond or
// so of work) and at every stage boundary, and the analysis then returns the error of
// reached(): "analysis_timeout" or "analysis_cancelled". Without either it never stops.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>

#include "core/base/result.h"

namespace reebdex {

class AnalysisDeadline {
 public:
  using Clock = std::chrono::steady_clock;

  AnalysisDeadline() = default;  // never reached
  // `should_stop` must keep answering true once it has (a closed connection stays closed), and
  // be cheap: it is called at every check.
  AnalysisDeadline(Clock::time_point at, std::function<bool()> should_stop);
  // `seconds` from now; 0 or less: no time limit.
  static AnalysisDeadline after(double seconds, std::function<bool()> should_stop = {});

  // Whether the analysis should stop now (a clock read and the hook, no allocation).
  bool passed() const {
    return (has_limit_ && Clock::now() >= at_) || (should_stop_ && should_stop_());
  }
  // Why it should stop, if it should.
  std::optional<Error> reached() const;
  // The same time limit with `should_stop` in place of this deadline's hook: for work on another
  // thread, where that hook may not answer (the daemon's asks the calling thread's connection).
  AnalysisDeadline with_hook(std::function<bool()> should_stop) const;

 private:
  bool has_limit_ = false;
  Clock::time_point at_{};
  double limit_seconds_ = 0;  // for the message
  std::function<bool()> should_stop_;
};

// Checks a deadline every `Period` calls of tick() (a power of two), so that a loop of cheap
// steps pays a counter increment per step.
template <unsigned Period = 4096>
class DeadlineTicker {
  static_assert((Period & (Period - 1)) == 0);

 public:
  explicit DeadlineTicker(const AnalysisDeadline& deadline) : deadline_(deadline) {}
  // True once the deadline has passed (checked on every Period-th call, then on every call).
  bool tick() {
    if (stopped_) return true;
    if ((++count_ & (Period - 1)) != 0) return false;
    return stopped_ = deadline_.passed();
  }

 private:
  const AnalysisDeadline& deadline_;
  unsigned count_ = 0;
  bool stopped_ = false;
};

// For the readers' loops, which return errors: the deadline's error, checked at every 4096th step.
inline std::optional<Error> deadline_error_at(const AnalysisDeadline* deadline,
                                              std::uint64_t step) {
  if (!deadline || (step & 4095) != 0) return std::nullopt;
  return deadline->reached();
}

}  // namespace reebdex
