// What every route handler works with: the request as a Call, its Reply, JSON answers and errors,
// and the steps that several routes share (query integers, an uploaded mesh and its format). The
// handlers themselves are in api/routes/, each resource's beside its entries of the route table
// (api/route_table.h); each parses, makes one call to the catalog and serialises.
#pragma once

#include <httplib.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "api/json_body.h"
#include "api/routes.h"
#include "core/base/result.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/model_index.h"

namespace reebdex {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start);

// One request as a handler sees it.
struct Call {
  ApiContext& ctx;
  const httplib::Request& req;
  httplib::Response& res;
  const httplib::ContentReader* reader;
  bool body_read = false;

  std::string segment(int i) const { return req.matches[i].str(); }
  std::string query(const char* name) const {
    return req.has_param(name) ? req.get_param_value(name) : std::string();
  }
  Result<RequestBody> body() { return body(ctx.limits.body); }
  // A JSON body, read no further than kMaxJsonBodyBytes (api/json_body.h).
  Result<RequestBody> json_body() { return body(json_body_limits(ctx.limits.body)); }
  Result<RequestBody> body(const BodyLimits& limits) {
    body_read = true;
    if (!reader) return RequestBody{};
    Result<RequestBody> read = read_request_body(req, res, *reader, limits);
    if (!read)
      if (std::optional<Error> slow = ctx.body_too_slow()) return *slow;
    return read;
  }
};

struct Reply {
  int status = 200;
  nlohmann::json body;
  bool streamed = false;  // the handler has set the response's content itself
};

Reply ok(nlohmann::json body, int status = 200);
Reply no_content();

// A body with a Content-Length that cpp-httplib sends as is: it compresses only set_content()
// bodies and chunked providers.
void set_uncompressed_content(httplib::Response& res, std::string body, const char* type);
void set_uncompressed_content(httplib::Response& res, std::shared_ptr<const std::string> bytes,
                              const char* type);
// JSON, uncompressed from 64 KiB on (brotli at quality 11 takes seconds on large answers).
void send_json(httplib::Response& res, int status, const nlohmann::json& body);
// The error's JSON body with its status (and WWW-Authenticate for 401), counted in the metrics.
void send_error(ApiContext& ctx, httplib::Response& res, const Error& error);
Error encoded_slash_error();

// ?name= as an integer in [min, max], `fallback` when absent; invalid_parameter otherwise.
Result<long long> int_param(const Call& call, const char* name, long long fallback, long long min,
                            long long max);
std::string model_location(const std::string& collection, const std::string& id);

struct Upload {
  RequestBody body;
  MeshFormat format = MeshFormat::unknown;
};

// A query parameter, else the multipart field of that name, else "".
std::string field_or_query(const Call& call, const RequestBody& body, const char* name);
Result<Upload> read_upload(Call& call);
// ?name=1 (or true).
bool flag_param(const Call& call, const char* name);
// ?geometry=1 (or true): the answer also holds the analysed mesh with its per-face charts.
bool wants_geometry(const Call& call);

}  // namespace reebdex
