#include "storage/utc_timestamp.h"

#include <cstdio>
#include <ctime>

namespace reebdex {

std::string iso8601_utc(std::chrono::system_clock::time_point time) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(time);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[64];  // room for any int year, to keep -Wformat-truncation quiet
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec);
  return text;
}

std::string iso8601_utc_now() {
  return iso8601_utc(std::chrono::system_clock::now());
}

}  // namespace reebdex
