// Everything the HTTP API shows of an index, as one JSON value: every collection (its creation
// time) and every model in it (its summary and the SHA-256 of its stored mesh). Equal
// fingerprints before and after a request mean the request changed nothing that can be read.
#pragma once

#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>

#include "api/url_text.h"
#include "storage/model_index.h"

namespace reebdex::testing {

// {"collections": {NAME: {"created_at", "models": {ID: {summary..., "mesh_sha256"}}}}}, or a
// string saying which read failed.
inline nlohmann::json index_fingerprint(httplib::Client& client, const httplib::Headers& auth) {
  using nlohmann::json;
  auto list = client.Get("/v1/collections", auth);
  if (!list || list->status != 200) return "GET /v1/collections failed";
  json collections = json::object();
  const json listed = json::parse(list->body);
  for (const json& c : listed["collections"]) {
    const std::string name = c["name"];
    const std::string base = "/v1/collections/" + percent_encode_segment(name);
    json models = json::object();
    auto page = client.Get(base + "/models?limit=1000", auth);
    if (!page || page->status != 200) return "GET " + base + "/models failed";
    const json paged = json::parse(page->body);
    for (json m : paged["results"]) {
      const std::string id = m["id"];
      auto mesh = client.Get(base + "/models/" + percent_encode_segment(id) + "/mesh", auth);
      if (!mesh || mesh->status != 200) return "GET the mesh of " + id + " failed";
      m["mesh_sha256"] = sha256_hex(mesh->body);
      models[id] = m;
    }
    if (paged["total"] != models.size()) return base + ": total != models";
    collections[name] = {{"created_at", c["created_at"]}, {"models", models}};
  }
  return {{"collections", collections}};
}

}  // namespace reebdex::testing
