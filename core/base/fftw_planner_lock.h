// FFTW's planner (plan creation and destruction) keeps global state and is not thread-safe, while
// executing a plan is: every FFTW user in core plans and destroys under this one lock, so that
// the daemon's analyses, one per thread, can each make their own plans.
#pragma once

#include <mutex>

namespace reebdex {

// Held while creating or destroying an FFTW plan.
std::unique_lock<std::mutex> lock_fftw_planner();

}  // namespace reebdex
