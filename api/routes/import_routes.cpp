// The routes of bulk imports: many meshes into a collection in one request, answered 202 with a
// task that is stored in the background (catalog/import_tasks.h), and the tasks: their progress,
// and cancelling one.
#include <set>
#include <sstream>

#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/url_text.h"
#include "catalog/import_tasks.h"

namespace reebdex {
namespace {

using nlohmann::json;

// Meshes in one import at most: each multipart part is a mesh, besides "ids" and "labels".
constexpr std::size_t kMaxImportMeshes = 10'000;

json report_to_json(const TaskReport& r) {
  json failures = json::array();
  for (const ImportFailure& f : r.failures)
    failures.push_back({{"id", f.id}, {"code", f.code}, {"message", f.message}});
  return {{"id", r.id},
          {"collection", r.collection},
          {"state", task_state_name(r.state)},
          {"total", r.total},
          {"done", r.done},
          {"failed", r.failed},
          {"failures", failures},
          {"seconds", r.seconds},
          {"models_per_second", r.models_per_second},
          {"eta_seconds", r.eta_seconds ? json(*r.eta_seconds) : json()}};
}

// A field of one line per mesh, or none.
Result<std::vector<std::string>> lines_of(const RequestBody& body, const char* field,
                                          std::size_t meshes) {
  const auto found = body.fields.find(field);
  if (found == body.fields.end()) return std::vector<std::string>();
  std::vector<std::string> lines;
  std::istringstream in(found->second);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  if (lines.size() != meshes)
    return make_error("invalid_parameter", std::string("\"") + field + "\" has " +
                                               std::to_string(lines.size()) + " lines for " +
                                               std::to_string(meshes) +
                                               " mesh parts: give one per mesh, in order");
  return lines;
}

// What the import stores: each part's id (the "ids" line, else its file name's stem), label and
// format (from its file name or Content-Type; a part of no known format fails in the task).
Result<std::vector<ModelUpload>> uploads_of(RequestBody& body) {
  Result<std::vector<std::string>> ids = lines_of(body, "ids", body.meshes.size());
  if (!ids) return ids.error();
  Result<std::vector<std::string>> labels = lines_of(body, "labels", body.meshes.size());
  if (!labels) return labels.error();
  std::vector<ModelUpload> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < body.meshes.size(); ++i) {
    BodyPart& part = body.meshes[i];
    ModelUpload u;
    u.id = ids->empty() ? default_model_id(part.filename, part.bytes) : (*ids)[i];
    if (u.id.empty())
      return make_error("invalid_id", "mesh part " + std::to_string(i + 1) +
                                          " has no id: give it a file name or an \"ids\" line");
    if (!seen.insert(u.id).second)
      return make_error("invalid_id", "the id " + u.id + " is given to two meshes of the import");
    u.label = labels->empty() ? std::string() : (*labels)[i];
    Result<MeshFormat> format =
        choose_mesh_format("", part.filename, part.content_type, part.bytes);
    u.format = format ? *format : MeshFormat::unknown;
    u.bytes = std::move(part.bytes);
    out.push_back(std::move(u));
  }
  return out;
}

Result<Reply> import_meshes(Call& call) {
  // Before the body is read: a missing collection costs no upload.
  if (auto missing = call.ctx.catalog.check_collection(call.segment(1))) return *missing;
  if (!call.req.is_multipart_form_data())
    return make_error("unsupported_media_type",
                      "an import is multipart/form-data: one part named \"mesh\" per mesh, and "
                      "optional \"ids\" and \"labels\" fields of one line per mesh");
  BodyLimits limits = call.ctx.limits.body;
  limits.many_meshes = true;
  limits.max_parts = kMaxImportMeshes + 2;
  limits.max_field_bytes = std::size_t(4) << 20;
  Result<RequestBody> body = call.body(limits);
  if (!body) return body.error();
  Result<std::vector<ModelUpload>> uploads = uploads_of(*body);
  if (!uploads) return uploads.error();
  auto task = call.ctx.imports->start(call.segment(1), std::move(*uploads));
  if (!task) return task.error();
  call.res.set_header("Location", "/v1/tasks/" + percent_encode_segment(task->id));
  return ok(report_to_json(*task), 202);
}

Result<Reply> list_tasks(Call& call) {
  json out = json::array();
  for (const TaskReport& r : call.ctx.imports->reports()) out.push_back(report_to_json(r));
  return ok({{"tasks", out}});
}

Result<Reply> get_task(Call& call) {
  auto report = call.ctx.imports->report(call.segment(1));
  if (!report) return report.error();
  return ok(report_to_json(*report));
}

// Stops taking meshes; answers once the meshes in flight are stored, with the final report.
Result<Reply> cancel_task(Call& call) {
  auto report = call.ctx.imports->cancel(call.segment(1));
  if (!report) return report.error();
  return ok(report_to_json(*report));
}

constexpr RouteSpec kImportRoutes[] = {
    {.method = "POST",
     .path = "/v1/collections/{collection}/import",
     .access = Access::write,
     .body = true,
     .mesh = true,
     .handler = import_meshes,
     .summary = "import many meshes: answered 202 with a task"},
    {.method = "GET",
     .path = "/v1/tasks",
     .access = Access::read,
     .handler = list_tasks,
     .summary = "the daemon's import tasks, newest first"},
    {.method = "GET",
     .path = "/v1/tasks/{task}",
     .access = Access::read,
     .handler = get_task,
     .summary = "an import's progress: done, failed with codes, rate, time left"},
    {.method = "DELETE",
     .path = "/v1/tasks/{task}",
     .access = Access::write,
     .handler = cancel_task,
     .summary = "cancel an import: the meshes in flight finish"},
};

}  // namespace

std::span<const RouteSpec> import_routes() {
  return kImportRoutes;
}

}  // namespace reebdex
