// Which browsers' requests the daemon takes. A keyless daemon on loopback (the quick start) is
// reachable by every page a local browser opens: a foreign page can POST to it (a text/plain
// form needs no preflight), and a name rebound to 127.0.0.1 makes its requests look local (DNS
// rebinding). So: without keys only requests addressed to a loopback name are served, and a
// write that a browser sends from a page of another origin is refused, unless that origin was
// named with --cors-origin.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

struct OriginPolicy {
  bool loopback_hosts_only = false;       // set when no key is configured
  std::vector<std::string> cors_origins;  // exact origins, "https://app.example.org:8443"
};

// nullopt when the request may go on; else host_not_allowed or origin_not_allowed (403).
// `host` is the Host header ("" if none), `origin` the Origin header if there is one.
std::optional<Error> check_request_origin(const OriginPolicy& policy, std::string_view method,
                                          std::string_view host,
                                          std::optional<std::string_view> origin);

bool is_cors_origin(const OriginPolicy& policy, std::string_view origin);

// "localhost", or an address (not a name) in 127.0.0.0/8 or ::1. A name that merely starts like
// one ("127.example.com") may resolve to any interface.
bool is_loopback_address(const std::string& host);

// A Host header naming a loopback address: "127.0.0.1:8080", "localhost", "[::1]:8080".
bool is_loopback_host_header(std::string_view host);

// Whether an --cors-origin value is an origin: scheme "http" or "https", "://", a host, an
// optional port, nothing else (no path, no trailing '/').
bool is_origin_text(std::string_view origin);

}  // namespace reebdex
