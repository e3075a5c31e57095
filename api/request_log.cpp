#include "api/request_log.h"

#include <cstdio>

#include "api/url_text.h"
#include "storage/utc_timestamp.h"

namespace reebdex {

std::string request_log_line(std::string_view remote_addr, std::string_view method,
                             std::string_view target, int status, double ms) {
  char timing[32];
  std::snprintf(timing, sizeof timing, "%.1fms", ms);
  return iso8601_utc_now() + " " + (remote_addr.empty() ? "-" : std::string(remote_addr)) + " " +
         (method.empty() ? "-" : printable(method, 16)) + " " +
         (target.empty() ? "-" : printable(target_for_log(target), 400)) + " " +
         std::to_string(status) + " " + timing;
}

}  // namespace reebdex
