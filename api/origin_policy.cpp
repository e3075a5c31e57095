#include "api/origin_policy.h"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <algorithm>
#include <cctype>

namespace reebdex {
namespace {

bool is_safe_method(std::string_view method) {
  return method == "GET" || method == "HEAD" || method == "OPTIONS";
}

// The host part of a Host header: "[::1]:80" -> "::1", "localhost:80" -> "localhost".
std::optional<std::string> host_name(std::string_view host) {
  if (host.starts_with('[')) {
    const std::size_t close = host.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    const std::string_view rest = host.substr(close + 1);
    if (!rest.empty() && !rest.starts_with(':')) return std::nullopt;
    return std::string(host.substr(1, close - 1));
  }
  const std::size_t colon = host.find(':');
  return std::string(host.substr(0, colon));
}

bool is_port(std::string_view text) {
  return !text.empty() && text.size() <= 5 &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

bool is_loopback_address(const std::string& host) {
  if (host == "localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

bool is_loopback_host_header(std::string_view host) {
  const auto name = host_name(host);
  if (!name) return false;
  std::string lowered = *name;
  std::transform(lowered.begin(), lowered.end(), lowered.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  const std::size_t after = host.starts_with('[') ? host.find(']') + 1 : name->size();
  const std::string_view rest = host.substr(after);
  if (!rest.empty() && !(rest.starts_with(':') && is_port(rest.substr(1)))) return false;
  return is_loopback_address(lowered);
}

bool is_origin_text(std::string_view origin) {
  std::string_view rest;
  if (origin.starts_with("http://"))
    rest = origin.substr(7);
  else if (origin.starts_with("https://"))
    rest = origin.substr(8);
  else
    return false;
  if (rest.empty() || rest.find_first_of("/?#@ ") != std::string_view::npos) return false;
  return host_name(rest).has_value() && !host_name(rest)->empty();
}

bool is_cors_origin(const OriginPolicy& policy, std::string_view origin) {
  return std::find(policy.cors_origins.begin(), policy.cors_origins.end(), origin) !=
         policy.cors_origins.end();
}

std::optional<Error> check_request_origin(const OriginPolicy& policy, std::string_view method,
                                          std::string_view host,
                                          std::optional<std::string_view> origin) {
  if (policy.loopback_hosts_only && !is_loopback_host_header(host))
    return make_error("host_not_allowed",
                      "without keys the daemon serves only requests addressed to a loopback "
                      "name (Host: 127.0.0.1, localhost or [::1]), not '" +
                          std::string(host.substr(0, 100)) + "'");
  if (!origin || is_safe_method(method)) return std::nullopt;
  // The daemon's own page sends its own origin; a proxy in front may serve it over https.
  const std::string own = "http://" + std::string(host), own_tls = "https://" + std::string(host);
  if (*origin == own || *origin == own_tls || is_cors_origin(policy, *origin)) return std::nullopt;
  return make_error("origin_not_allowed",
                    "a " + std::string(method) + " from a page of another origin ('" +
                        std::string(origin->substr(0, 100)) +
                        "') is refused; start the daemon with --cors-origin ORIGIN to allow one");
}

}  // namespace reebdex
