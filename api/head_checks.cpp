#include "api/request_log.h"
#include "api/route_table.h"
#include "api/routes.h"

namespace reebdex {

void install_head_checks(HttpServer& server, ApiContext& ctx) {
  server.allowed_methods = [](const std::string& path) {
    std::string allow;
    return path_has_other_methods(path, &allow) ? allow : std::string();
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
