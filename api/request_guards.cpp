#include "api/request_guards.h"

#include <algorithm>
#include <string_view>

#include "api/url_text.h"

namespace reebdex {
namespace {

std::optional<std::string_view> header(const httplib::Request& req, const char* name) {
  const auto it = req.headers.find(name);
  if (it == req.headers.end()) return std::nullopt;
  return std::string_view(it->second);
}

}  // namespace

std::optional<Error> refused_origin(const OriginPolicy& policy, const httplib::Request& req,
                                    httplib::Response& res) {
  const auto origin = header(req, "Origin");
  if (origin && is_cors_origin(policy, *origin) && !res.has_header("Access-Control-Allow-Origin")) {
    res.set_header("Access-Control-Allow-Origin", std::string(*origin));
    res.set_header("Vary", "Origin");
  }
  return check_request_origin(policy, req.method, req.get_header_value("Host"), origin);
}

bool answer_cors_preflight(const OriginPolicy& policy, const httplib::Request& req,
                           httplib::Response& res) {
  std::string allow;
  const auto origin = header(req, "Origin");
  if (!origin || !is_cors_origin(policy, *origin) ||
      !req.has_header("Access-Control-Request-Method") || !path_has_other_methods(req.path, &allow))
    return false;
  res.status = 204;
  res.set_header("Access-Control-Allow-Methods", allow);
  res.set_header("Access-Control-Allow-Headers", "Authorization, Content-Type, Content-Encoding");
  res.set_header("Access-Control-Max-Age", "600");
  return true;
}

std::optional<Error> unknown_parameter(const RouteSpec& route, const httplib::Request& req) {
  for (const auto& [name, value] : req.params) {
    if (std::find(route.query.begin(), route.query.end(), name) != route.query.end()) continue;
    std::string accepted;
    for (const std::string_view taken : route.query)
      accepted += (accepted.empty() ? "" : ", ") + std::string(taken);
    return make_error(
        "invalid_parameter",
        "unknown query parameter '" + printable(name, 64) + "' for " + std::string(route.method) +
            " " + std::string(route.path) +
            (accepted.empty() ? " (it takes none)" : " (accepted: " + accepted + ")"));
  }
  return std::nullopt;
}

std::optional<std::string> repeated_parameter(const RouteSpec& route, const httplib::Request& req) {
  for (auto it = req.params.begin(); it != req.params.end(); ++it) {
    const auto next = std::next(it);
    if (next != req.params.end() && next->first == it->first &&
        std::find(route.repeatable.begin(), route.repeatable.end(), it->first) ==
            route.repeatable.end())
      return it->first;
  }
  return std::nullopt;
}

}  // namespace reebdex
