// Checks on a parsed request that every route shares, before its handler runs: the Host and
// Origin rules of api/origin_policy.h with their CORS answers, unknown and repeated query
// parameters.
#pragma once

#include <httplib.h>

#include <optional>
#include <string>

#include "api/origin_policy.h"
#include "api/route_table.h"
#include "core/base/result.h"

namespace reebdex {

// The Host and Origin rules; a request from a --cors-origin page gets that origin's
// Access-Control-Allow-Origin (and Vary: Origin) on whatever it is answered.
std::optional<Error> refused_origin(const OriginPolicy& policy, const httplib::Request& req,
                                    httplib::Response& res);

// Answers a CORS preflight (OPTIONS from a --cors-origin page, on a routed path) with 204 and
// what the page may send; false for any other OPTIONS.
bool answer_cors_preflight(const OriginPolicy& policy, const httplib::Request& req,
                           httplib::Response& res);

// "invalid_parameter" naming the first query parameter that `route` does not take (a typo such
// as ?lable= would otherwise be ignored), and the ones it does.
std::optional<Error> unknown_parameter(const RouteSpec& route, const httplib::Request& req);

// The first query parameter given twice (?k=1&k=5: which one was meant?) that the route does not
// take repeatedly, if any.
std::optional<std::string> repeated_parameter(const RouteSpec& route, const httplib::Request& req);

}  // namespace reebdex
