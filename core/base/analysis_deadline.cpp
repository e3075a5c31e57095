#include "core/base/analysis_deadline.h"

#include <cstdio>
#include <string>
#include <utility>

namespace reebdex {

AnalysisDeadline::AnalysisDeadline(Clock::time_point at, std::function<bool()> should_stop)
    : has_limit_(true), at_(at), should_stop_(std::move(should_stop)) {
  limit_seconds_ = std::chrono::duration<double>(at_ - Clock::now()).count();
}

AnalysisDeadline AnalysisDeadline::after(double seconds, std::function<bool()> should_stop) {
  AnalysisDeadline deadline;
  deadline.should_stop_ = std::move(should_stop);
  if (seconds > 0) {
    deadline.has_limit_ = true;
    deadline.limit_seconds_ = seconds;
    deadline.at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(seconds));
  }
  return deadline;
}

AnalysisDeadline AnalysisDeadline::with_hook(std::function<bool()> should_stop) const {
  AnalysisDeadline deadline = *this;
  deadline.should_stop_ = std::move(should_stop);
  return deadline;
}

std::optional<Error> AnalysisDeadline::reached() const {
  // The hook first: a client that has gone needs no answer, whatever the clock says.
  if (should_stop_ && should_stop_())
    return make_error("analysis_cancelled", "the analysis was abandoned: its client has gone");
  if (has_limit_ && Clock::now() >= at_) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", limit_seconds_);
    return make_error("analysis_timeout",
                      std::string("the analysis took longer than the limit of ") + seconds +
                          " s; try a smaller mesh (fewer vertices), or later");
  }
  return std::nullopt;
}

}  // namespace reebdex
