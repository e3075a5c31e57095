#include "core/base/fftw_planner_lock.h"

namespace reebdex {

std::unique_lock<std::mutex> lock_fftw_planner() {
  // The one process-wide mutex core has: it guards FFTW's own process-wide planner.
  static std::mutex planner;
  return std::unique_lock<std::mutex>(planner);
}

}  // namespace reebdex
