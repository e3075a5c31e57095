#include "api/routes.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "api/error_status.h"
#include "api/request_analysis.h"
#include "api/request_guards.h"
#include "api/request_log.h"
#include "api/route_call.h"
#include "api/route_table.h"
#include "api/signature_json.h"
#include "api/url_text.h"

namespace reebdex {
namespace {

using nlohmann::json;

// What the request being served on this thread has shown so far. cpp-httplib serves a request
// on one thread from its first line to its log line, so this is per request.
struct RequestState {
  bool active = false;
  bool after_expect = false;  // begun by the Expect: 100-continue handler, before pre-routing
  Clock::time_point start;
  const RouteSpec* route = nullptr;
};
thread_local RequestState t_request;

// A request's first hook starts its clock: the Expect handler when there is one, else the
// pre-routing handler (or a handler, should neither have run).
void begin_request() {
  if (t_request.active) return;
  t_request = RequestState{true, false, Clock::now(), nullptr};
}
void begin_request_at_expect() {
  t_request = RequestState{true, true, Clock::now(), nullptr};
}
void begin_request_at_pre_routing() {
  if (!(t_request.active && t_request.after_expect))
    t_request = RequestState{true, false, Clock::now(), nullptr};
  t_request.after_expect = false;
}

// ---- the common path of every routed request ----

void run(ApiContext& ctx, const RouteSpec& spec, const httplib::Request& req,
         httplib::Response& res, const httplib::ContentReader* reader) {
  begin_request();
  t_request.route = &spec;
  Call call{ctx, req, res, reader};
  bool refused_key = false;
  Result<Reply> reply = [&]() -> Result<Reply> {
    if (auto refused = ctx.keys.check(spec.access, req.get_header_value("Authorization"))) {
      refused_key = true;
      return *refused;
    }
    if (target_has_encoded_slash(req.target)) return encoded_slash_error();
    // Before the handler, so before any body is read.
    if (auto unknown = unknown_parameter(spec, req)) return *unknown;
    if (auto repeated = repeated_parameter(spec, req))
      return make_error("invalid_parameter",
                        "the query parameter " + *repeated + " is given more than once");
    try {
      return spec.handler(call);
    } catch (const std::bad_alloc&) {
      return make_error("out_of_memory", "not enough memory for this request");
    } catch (const std::exception& e) {
      if (ctx.log) ctx.log(std::string("internal error: ") + e.what());
      return make_error("internal_error", "an unexpected error occurred");
    }
  }();
  if (refused_key && reader) {
    // Not read at the client's pace: the connection closes once the answer is sent (a moment
    // of what the client still sends is dropped then, api/waiting_connections.h).
    res.set_header("Connection", "close");
  } else if (reader && !call.body_read) {
    try {
      drain_request_body(req, res, *reader, ctx.limits.body);
    } catch (const std::exception&) {
      res.set_header("Connection", "close");
    }
  }
  if (!reply) {
    send_error(ctx, res, reply.error());
    return;
  }
  if (!reply->streamed) send_json(res, reply->status, reply->body);
  res.status = reply->status;
}

std::string status_message(int status, const httplib::Request& req, const ApiContext& ctx) {
  switch (status) {
    case 404:
      return "no route for " + req.method + " " + req.path;
    case 413:
      return "the request body is larger than the limit of " +
             std::to_string(ctx.limits.body.max_bytes) + " bytes";
    case 414:
      return "the request target is too long";
    case 415:
      return "unsupported Content-Encoding";
    case 400:
      return "malformed request";
    default:
      return "the request failed with status " + std::to_string(status);
  }
}

bool expects_body(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "PATCH";
}

// The JSON answer for a request no route took: 404, or 405 (with Allow) when the path exists
// with other methods; other statuses cpp-httplib set on its own get their own codes.
void answer_unrouted(ApiContext& ctx, const httplib::Request& req, httplib::Response& res,
                     int status) {
  if (status == 404 && target_has_encoded_slash(req.target)) {
    send_error(ctx, res, encoded_slash_error());
    return;
  }
  std::string message = status_message(status, req, ctx);
  std::string allow;
  if (status == 404 && !req.path.empty() && path_has_other_methods(req.path, &allow)) {
    status = 405;
    res.set_header("Allow", allow);
    message = req.method + " is not allowed on " + req.path + " (allowed: " + allow + ")";
  }
  const Error error = make_error(error_code_for_status(status), message);
  send_json(res, status, error_to_json(error));
  ctx.metrics.record_error(error.code);
}

}  // namespace

ApiContext::ApiContext(ModelIndex& index_, std::string db_path_, int concurrent_analyses)
    : index(index_),
      catalog(
          index_, CatalogOptions{},
          [this](std::string_view bytes, MeshFormat format, const AnalysisOptions& options,
                 double* ms) { return analyse_for_request(*this, bytes, format, options, ms); }),
      db_path(std::move(db_path_)) {
  if (concurrent_analyses <= 0)
    concurrent_analyses = int(std::max(1u, std::thread::hardware_concurrency()));
  analysis_slots = std::make_unique<AdmissionQueue>(concurrent_analyses);
  // As many meshes at once as there are analysis slots: each import keeps the cores busy.
  imports = std::make_unique<ImportTasks>(catalog, concurrent_analyses);
}

void install_routes(httplib::Server& server, ApiContext& ctx) {
  for (const RouteSpec& spec : route_table()) {
    const std::string pattern = route_regex(spec.path);
    const RouteSpec* s = &spec;
    if (spec.method == "GET") {
      server.Get(pattern, [&ctx, s](const httplib::Request& req, httplib::Response& res) {
        run(ctx, *s, req, res, nullptr);
      });
      continue;
    }
    auto with_body = [&ctx, s](const httplib::Request& req, httplib::Response& res,
                               const httplib::ContentReader& reader) {
      run(ctx, *s, req, res, &reader);
    };
    if (spec.method == "POST")
      server.Post(pattern, with_body);
    else if (spec.method == "PUT")
      server.Put(pattern, with_body);
    else if (spec.method == "PATCH")
      server.Patch(pattern, with_body);
    else if (spec.method == "DELETE")
      server.Delete(pattern, with_body);
  }

  server.set_payload_max_length(ctx.limits.body.max_bytes);

  // Before the body: refuse what cannot be read within the limits.
  server.set_pre_routing_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
    begin_request_at_pre_routing();
    using R = httplib::Server::HandlerResponse;
    if (auto refused = refused_origin(ctx.origins, req, res)) {
      t_request.route = find_route(req.method, req.path);
      send_error(ctx, res, *refused);
      res.set_header("Connection", "close");
      return R::Handled;
    }
    // OPTIONS: a CORS preflight, or else the path's methods (405 for OPTIONS itself).
    if (req.method == "OPTIONS") {
      if (!answer_cors_preflight(ctx.origins, req, res)) answer_unrouted(ctx, req, res, 404);
      return R::Handled;
    }
    if (auto unreadable = body_header_error(req)) {
      t_request.route = find_route(req.method, req.path);
      send_error(ctx, res, *unreadable);
      res.set_header("Connection", "close");
      return R::Handled;
    }
    if (expects_body(req.method) && !declares_body(req)) {
      // No body announced. cpp-httplib would read until the connection closes before looking
      // for a route, so answer here: 404/405 without a route, mesh_missing for a route that takes a
      // mesh, 411 for another that needs a body;
      // the others (POST /v1/snapshot) go on with an empty body.
      const RouteSpec* spec = find_route(req.method, req.path);
      if (!spec) {
        answer_unrouted(ctx, req, res, 404);
        res.set_header("Connection", "close");
        return R::Handled;
      }
      if (spec->body) {
        t_request.route = spec;
        // The key first, as for any request: without it nothing is said of the route's body.
        if (auto refused = ctx.keys.check(spec->access, req.get_header_value("Authorization"))) {
          send_error(ctx, res, *refused);
          res.set_header("Connection", "close");
          return R::Handled;
        }
        send_error(ctx, res,
                   spec->mesh ? make_error("mesh_missing",
                                           "the request has no body: send the mesh as the body "
                                           "(with a Content-Length, or chunked)")
                              : make_error("length_required",
                                           "send the body with a Content-Length or "
                                           "Transfer-Encoding: chunked"));
        res.set_header("Connection", "close");
        return R::Handled;
      }
    }
    // No route takes the body: cpp-httplib would read all of it before answering 404.
    if (declares_body(req) && !find_route(req.method, req.path)) {
      answer_unrouted(ctx, req, res, 404);
      res.set_header("Connection", "close");
      return R::Handled;
    }
    // A Content-Length so large that reading it only to drop it is not worth it: answer now
    // and let the connection close. (Smaller excesses are read and dropped by cpp-httplib, so
    // that the client gets the 413 cleanly.)
    if (req.has_header("Content-Length")) {
      const auto length = req.get_header_value<std::uint64_t>("Content-Length");
      if (length > ctx.limits.body.max_bytes + ctx.limits.body.drain_bytes) {
        send_error(ctx, res, make_error("body_too_large", status_message(413, req, ctx)));
        res.set_header("Connection", "close");
        return R::Handled;
      }
    }
    return R::Unhandled;
  });

  // "Expect: 100-continue": refuse a missing key, an unknown query parameter or a too large body
  // before the client sends it.
  server.set_expect_100_continue_handler(
      [&ctx](const httplib::Request& req, httplib::Response& res) {
        begin_request_at_expect();
        if (auto refused = refused_origin(ctx.origins, req, res)) {
          t_request.route = find_route(req.method, req.path);
          send_error(ctx, res, *refused);
          res.set_header("Connection", "close");
          return res.status;
        }
        if (const RouteSpec* spec = find_route(req.method, req.path)) {
          t_request.route = spec;
          std::optional<Error> refused =
              ctx.keys.check(spec->access, req.get_header_value("Authorization"));
          if (!refused) refused = unknown_parameter(*spec, req);
          if (refused) {
            send_error(ctx, res, *refused);
            res.set_header("Connection", "close");
            return res.status;
          }
        }
        if (req.has_header("Content-Length") &&
            req.get_header_value<std::uint64_t>("Content-Length") > ctx.limits.body.max_bytes) {
          send_error(ctx, res, make_error("body_too_large", status_message(413, req, ctx)));
          res.set_header("Connection", "close");
          return res.status;
        }
        return 100;
      });

  // Statuses that cpp-httplib set on its own (no route, a body over the Content-Length limit,
  // a request it could not parse) get the same JSON error body as everything else.
  server.set_error_handler(httplib::Server::HandlerWithResponse(
      [&ctx](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        answer_unrouted(ctx, req, res, res.status);
        return httplib::Server::HandlerResponse::Handled;
      }));

  server.set_exception_handler(
      [&ctx](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
        send_error(ctx, res, make_error("internal_error", "an unexpected error occurred"));
      });

  server.set_logger([&ctx](const httplib::Request& req, const httplib::Response& res) {
    const double ms = t_request.active ? ms_since(t_request.start) : 0.0;
    const std::string_view route = t_request.route ? t_request.route->path : "unmatched";
    ctx.metrics.record_request(route, res.status, ms / 1000);
    if (ctx.log) ctx.log(request_log_line(req.remote_addr, req.method, req.target, res.status, ms));
    t_request = RequestState{};
    return_memory_after_request();
  });
}

}  // namespace reebdex
