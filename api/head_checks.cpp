#include <algorithm>
#include <cctype>
#include <string_view>

#include "api/request_log.h"
#include "api/route_table.h"
#include "api/routes.h"

namespace reebdex {
namespace {

bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// /health and /ready have workers of their own; a request is keyed when it holds a key the
// daemon has, or the daemon has none (all of its clients are then local).
RequestClass request_class(const ApiContext& ctx, const RequestHead& head) {
  const std::string_view target = head.target;
  const std::string_view path = target.substr(0, target.find('?'));
  if ((head.method == "GET" || head.method == "HEAD") && (path == "/health" || path == "/ready"))
    return RequestClass::health;
  if (!ctx.keys.any()) return RequestClass::keyed;
  for (const auto& [name, value] : head.fields)
    if (same_name(name, "Authorization") && ctx.keys.recognises(value)) return RequestClass::keyed;
  return RequestClass::unauthenticated;
}

// A request without a known key to a route that needs one, from a page of no origin: the refusal
// (401, 403) the worker would give, decided from the head. With an Origin the worker answers, so
// that an allowed page's refusal carries its CORS headers.
std::optional<Error> refusal_without_key(const ApiContext& ctx, const RequestHead& head) {
  std::string_view authorization;
  bool seen = false;
  for (const auto& [name, value] : head.fields) {
    if (same_name(name, "Origin")) return std::nullopt;
    if (!seen && same_name(name, "Authorization")) {
      authorization = value;
      seen = true;
    }
  }
  const std::string_view target = head.target;
  const RouteSpec* spec = find_route(head.method, std::string(target.substr(0, target.find('?'))));
  if (!spec) return std::nullopt;  // 404, 405, a preflight: the worker's
  return ctx.keys.check(spec->access, authorization);
}

}  // namespace

void install_head_checks(HttpServer& server, ApiContext& ctx) {
  server.allowed_methods = [](const std::string& path) {
    std::string allow;
    return path_has_other_methods(path, &allow) ? allow : std::string();
  };
  server.classify = [&ctx](const RequestHead& head) { return request_class(ctx, head); };
  server.refuse_without_key = [&ctx](const RequestHead& head) {
    return refusal_without_key(ctx, head);
  };
  server.on_refusal = [&ctx](const HeadRefusal& refusal) {
    ctx.metrics.record_error(refusal.error.code);
    ctx.metrics.record_request("unmatched", refusal.status, 0);
    if (ctx.log)
      ctx.log(
          request_log_line(refusal.remote_addr, refusal.method, refusal.target, refusal.status, 0));
  };
}

}  // namespace reebdex
