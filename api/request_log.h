// The daemon's one log line per request: time, client, method, target (its query hidden), status
// and milliseconds; never a header's content.
#pragma once

#include <string>
#include <string_view>

namespace reebdex {

std::string request_log_line(std::string_view remote_addr, std::string_view method,
                             std::string_view target, int status, double ms);

}  // namespace reebdex
