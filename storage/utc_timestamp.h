// When rows were created, as stored: UTC, ISO 8601 to the second ("2024-05-01T12:34:56Z"), so
// that timestamps sort as text.
#pragma once

#include <chrono>
#include <string>

namespace reebdex {

std::string iso8601_utc(std::chrono::system_clock::time_point time);
std::string iso8601_utc_now();

}  // namespace reebdex
