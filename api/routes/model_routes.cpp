// The routes of models: list, add, replace, read, delete, the stored mesh and its charts.
#include "api/collection_request.h"
#include "api/geometry_json.h"
#include "api/model_json.h"
#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/signature_json.h"
#include "api/url_text.h"
#include "storage/name_validation.h"

namespace reebdex {
namespace {

using nlohmann::json;

Result<Reply> list_models(Call& call) {
  const auto offset = int_param(call, "offset", 0, 0, std::numeric_limits<std::int64_t>::max());
  if (!offset) return offset.error();
  const auto limit =
      int_param(call, "limit", call.ctx.limits.default_page, 1, call.ctx.limits.max_page);
  if (!limit) return limit.error();
  auto page = call.ctx.catalog.models(call.segment(1), *offset, *limit);
  if (!page) return page.error();
  json results = json::array();
  for (const ModelSummary& m : page->models) results.push_back(model_summary_to_json(m));
  return ok({{"results", results}, {"offset", *offset}, {"limit", *limit}, {"total", page->total}});
}

// The upload of POST .../models (id from ?id=, the multipart field "id", the file name, or the
// content hash) and PUT .../models/{id}, with its id and label checked.
Result<ModelUpload> model_upload(Call& call, bool replace) {
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  std::string id = replace ? call.segment(2) : field_or_query(call, upload->body, "id");
  const bool id_given = !id.empty();
  if (!id_given) id = default_model_id(upload->body.filename, upload->body.bytes);
  if (auto problem = invalid_id_reason(id)) return make_error("invalid_id", *problem);
  std::string label = field_or_query(call, upload->body, "label");
  if (auto problem = check_label(label)) return *problem;
  ModelUpload out{std::move(id),  std::move(label), std::move(upload->body.bytes),
                  upload->format, std::nullopt,     id_given};
  if (const std::string payload = field_or_query(call, upload->body, "payload"); !payload.empty()) {
    Result<SharedPayload> parsed = parse_payload(payload);
    if (!parsed) return parsed.error();
    out.payload = std::move(*parsed);
  }
  return out;
}

Result<Reply> store_model(Call& call, bool replace) {
  const std::string collection = call.segment(1);
  // Before the body is read: a missing collection costs no upload.
  if (auto missing = call.ctx.catalog.check_collection(collection)) return *missing;
  Result<ModelUpload> upload = model_upload(call, replace);
  if (!upload) return upload.error();
  const MeshFormat format = upload->format;
  auto stored = call.ctx.catalog.put_model(collection, std::move(*upload), replace);
  if (!stored) return stored.error();

  // What a GET of the model answers (its charts as the index stores them, so that both agree bit
  // for bit), plus what only the write knows.
  json out = model_summary_to_json(stored->summary);
  out["charts"] = stored_charts_to_json(stored->charts, flag_param(call, "signatures"));
  call.res.set_header("Location", model_location(collection, stored->summary.id));
  if (stored->existing) {  // these bytes were stored already, under that id: nothing added
    out["existing"] = true;
    return ok(out, 200);
  }
  out["format"] = mesh_format_name(format);
  out["repairs"] = repairs_to_json(stored->analysis->clean.repairs);
  out["timings_ms"] = timings_to_json(*stored->analysis);
  return ok(out, stored->summary.replaced ? 200 : 201);
}

Result<Reply> add_model(Call& call) {
  return store_model(call, false);
}
Result<Reply> put_model(Call& call) {
  return store_model(call, true);
}

Result<Reply> get_model(Call& call) {
  auto view = call.ctx.catalog.model(call.segment(1), call.segment(2));
  if (!view) return view.error();
  json out = model_summary_to_json(view->summary);
  if (view->damage) {
    out["damaged"] = *view->damage;  // left out of ranking: its charts are not served
  } else {
    out["charts"] = stored_charts_to_json(view->charts, flag_param(call, "signatures"));
  }
  return ok(out);
}

// {"payload": {...}}: the model's payload replaced, nothing analysed.
Result<Reply> patch_model(Call& call) {
  Result<RequestBody> body = call.json_body();
  if (!body) return body.error();
  Result<SharedPayload> payload = parse_payload_request(body->bytes);
  if (!payload) return payload.error();
  auto summary = call.ctx.catalog.set_payload(call.segment(1), call.segment(2), *payload);
  if (!summary) return summary.error();
  return ok(model_summary_to_json(*summary));
}

Result<Reply> delete_model(Call& call) {
  auto done = call.ctx.catalog.delete_model(call.segment(1), call.segment(2));
  if (!done) return done.error();
  return no_content();
}

Result<Reply> get_model_mesh(Call& call) {
  const std::string id = call.segment(2);
  auto mesh = call.ctx.catalog.mesh(call.segment(1), id);
  if (!mesh) return mesh.error();
  const char* extension = mesh_format_name(mesh->format);
  const char* type = mesh->format == MeshFormat::stl       ? "model/stl"
                     : mesh->format == MeshFormat::obj     ? "model/obj"
                     : mesh->format == MeshFormat::glb     ? "model/gltf-binary"
                     : mesh->format == MeshFormat::gltf    ? "model/gltf+json"
                     : mesh->format == MeshFormat::threemf ? "model/3mf"
                     : mesh->format == MeshFormat::dae     ? "model/vnd.collada+xml"
                                                           : "application/octet-stream";
  call.res.status = 200;
  call.res.set_header("Content-Disposition", "attachment; filename*=UTF-8''" +
                                                 percent_encode_segment(id) + "." + extension);
  call.res.set_header("X-Mesh-Format", extension);
  call.res.set_content(std::move(mesh->bytes), type);
  return Reply{200, json(), true};
}

Result<Reply> get_model_thumbnail(Call& call) {
  auto png = call.ctx.catalog.thumbnail(call.segment(1), call.segment(2));
  if (!png) return png.error();
  call.res.status = 200;
  // Replacing the model replaces its thumbnail under the same URL: browsers ask again each time.
  call.res.set_header("Cache-Control", "no-cache");
  call.res.set_content(std::move(*png), "image/png");
  return Reply{200, json(), true};
}

// The stored mesh analysed again with its collection's settings, as the page draws it: the
// cleaned mesh with each triangle's chart, the Reeb graph and every chart's signature; the
// charts are those the index holds.
Result<Reply> get_model_charts(Call& call) {
  auto view = call.ctx.catalog.charts_view(call.segment(1), call.segment(2));
  if (!view) return view.error();
  json out = analysis_to_json(view->analysis);
  out["id"] = view->summary.id;
  out["label"] = view->summary.label;
  if (auto refused = add_geometry(out, view->analysis, call.ctx.limits.max_geometry_triangles))
    return *refused;
  return ok(out);
}

constexpr std::string_view kPage[] = {"offset", "limit"};
constexpr std::string_view kAddParameters[] = {"id",     "label",    "payload",
                                               "format", "filename", "signatures"};
constexpr std::string_view kPutParameters[] = {"label", "payload", "format", "filename",
                                               "signatures"};
constexpr std::string_view kGetParameters[] = {"signatures"};

constexpr RouteSpec kModelRoutes[] = {
    {.method = "GET",
     .path = "/v1/collections/{collection}/models",
     .access = Access::read,
     .query = kPage,
     .handler = list_models,
     .summary = "list models, paged"},
    {.method = "POST",
     .path = "/v1/collections/{collection}/models",
     .access = Access::write,
     .body = true,
     .mesh = true,
     .query = kAddParameters,
     .handler = add_model,
     .summary = "add a mesh"},
    {.method = "GET",
     .path = "/v1/collections/{collection}/models/{id}",
     .access = Access::read,
     .query = kGetParameters,
     .handler = get_model,
     .summary = "a model's summary and charts"},
    {.method = "PUT",
     .path = "/v1/collections/{collection}/models/{id}",
     .access = Access::write,
     .body = true,
     .mesh = true,
     .query = kPutParameters,
     .handler = put_model,
     .summary = "add or replace a mesh"},
    {.method = "PATCH",
     .path = "/v1/collections/{collection}/models/{id}",
     .access = Access::write,
     .body = true,
     .handler = patch_model,
     .summary = "change a model's payload"},
    {.method = "DELETE",
     .path = "/v1/collections/{collection}/models/{id}",
     .access = Access::write,
     .handler = delete_model,
     .summary = "delete a model"},
    {.method = "GET",
     .path = "/v1/collections/{collection}/models/{id}/mesh",
     .access = Access::read,
     .handler = get_model_mesh,
     .summary = "the stored mesh, as uploaded"},
    {.method = "GET",
     .path = "/v1/collections/{collection}/models/{id}/charts",
     .access = Access::read,
     .handler = get_model_charts,
     .summary = "a stored model's analysed mesh, per-face charts, Reeb graph, signatures"},
    {.method = "GET",
     .path = "/v1/collections/{collection}/models/{id}/thumbnail.png",
     .access = Access::read,
     .handler = get_model_thumbnail,
     .summary = "the model's thumbnail, made when it was stored"},
};

}  // namespace

std::span<const RouteSpec> model_routes() {
  return kModelRoutes;
}

}  // namespace reebdex
