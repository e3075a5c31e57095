#include "api/routes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <thread>

#include "api/collection_request.h"
#include "api/error_status.h"
#include "api/geometry_json.h"
#include "api/model_json.h"
#include "api/request_analysis.h"
#include "api/request_guards.h"
#include "api/request_log.h"
#include "api/route_table.h"
#include "api/signature_json.h"
#include "api/snapshot_copies.h"
#include "api/url_text.h"
#include "api/web_files.h"
#include "core/chart_set.h"
#include "core/ranking.h"
#include "storage/name_validation.h"

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;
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

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

// Bodies from this size on are sent as they are, never compressed: cpp-httplib (as Debian builds
// it) answers "Accept-Encoding: br", which every browser sends, with brotli at quality 11, about
// 3 s for a 500 kB model geometry or the page's script on this machine. Smaller bodies are left to
// cpp-httplib as before.
constexpr std::size_t kUncompressedFrom = 64 << 10;

// A body with a Content-Length that cpp-httplib sends as is: it compresses only set_content()
// bodies and chunked providers.
void set_uncompressed_content(httplib::Response& res, std::string body, const char* type) {
  auto bytes = std::make_shared<const std::string>(std::move(body));
  res.set_content_provider(
      bytes->size(), type,
      [bytes](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
        return sink.write(bytes->data() + offset, length);
      });
}

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  std::string text = dump(body);
  if (text.size() >= kUncompressedFrom)
    set_uncompressed_content(res, std::move(text), "application/json");
  else
    res.set_content(std::move(text), "application/json");
}

void send_error(ApiContext& ctx, httplib::Response& res, const Error& error) {
  const int status = http_status_for(error);
  send_json(res, status, error_to_json(error));
  if (status == 401) res.set_header("WWW-Authenticate", "Bearer");
  ctx.metrics.record_error(error.code);
}

Error encoded_slash_error() {
  return make_error("invalid_path",
                    "a path segment may not contain an encoded '/' (%2F): collection names and "
                    "model ids cannot contain '/'");
}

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
  Result<RequestBody> body() {
    body_read = true;
    if (!reader) return RequestBody{};
    return read_request_body(req, res, *reader, ctx.limits.body);
  }
};

struct Reply {
  int status = 200;
  json body;
  bool streamed = false;  // the handler has set the response's content itself
};

using Handler = Result<Reply> (*)(Call&);

Reply ok(json body, int status = 200) {
  return Reply{status, std::move(body), false};
}
Reply no_content() {
  return Reply{204, json(), true};
}

Result<long long> int_param(const Call& call, const char* name, long long fallback, long long min,
                            long long max) {
  const std::string text = call.query(name);
  if (text.empty()) return fallback;
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max)
    return make_error("invalid_parameter", std::string("?") + name + "= must be an integer from " +
                                               std::to_string(min) + " to " + std::to_string(max));
  return value;
}

Result<std::shared_ptr<const CollectionSnapshot>> snapshot_collection(const Call& call,
                                                                      const std::string& name) {
  auto collection = call.ctx.index.snapshot()->find(name);
  if (!collection) return make_error("collection_not_found", "no collection '" + name + "'");
  return collection;
}

int snapshot_position(const CollectionSnapshot& collection, const std::string& id) {
  const auto it = std::find(collection.ids.begin(), collection.ids.end(), id);
  return it == collection.ids.end() ? -1 : int(it - collection.ids.begin());
}

std::string model_location(const std::string& collection, const std::string& id) {
  return "/v1/collections/" + percent_encode_segment(collection) + "/models/" +
         percent_encode_segment(id);
}

// ---- uploads and analysis ----

struct Upload {
  RequestBody body;
  MeshFormat format = MeshFormat::unknown;
};

std::string field_or_query(const Call& call, const RequestBody& body, const char* name) {
  if (call.req.has_param(name)) return call.req.get_param_value(name);
  const auto it = body.fields.find(name);
  return it == body.fields.end() ? std::string() : it->second;
}

Result<Upload> read_upload(Call& call) {
  Result<RequestBody> body = call.body();
  if (!body) return body.error();
  Upload upload{std::move(*body)};
  std::string filename = upload.body.filename;
  if (filename.empty()) filename = field_or_query(call, upload.body, "filename");
  Result<MeshFormat> format =
      choose_mesh_format(field_or_query(call, upload.body, "format"), filename,
                         upload.body.content_type, upload.body.bytes);
  if (!format) return format.error();
  upload.format = *format;
  if (upload.body.filename.empty()) upload.body.filename = filename;
  return upload;
}

Result<MeshAnalysis> analyse(Call& call, const Upload& upload, double* ms) {
  return analyse_for_request(call.ctx, upload.body.bytes, upload.format, ms);
}

// ?geometry=1 (or true): the answer also holds the analysed mesh with its per-face charts.
bool wants_geometry(const Call& call) {
  const std::string value = call.query("geometry");
  return value == "1" || value == "true";
}

// ---- routes ----

Result<Reply> health(Call&) {
  return ok({{"status", "ok"}});
}

Result<Reply> ready(Call& call) {
  if (!call.ctx.ready.load())
    return make_error("not_ready", "the index is not loaded, or the daemon is stopping");
  const auto snapshot = call.ctx.index.snapshot();
  std::size_t models = 0;
  for (const auto& c : snapshot->collections) models += c->ids.size();
  return ok(
      {{"status", "ready"}, {"collections", snapshot->collections.size()}, {"models", models}});
}

Result<Reply> metrics(Call& call) {
  call.res.status = 200;
  call.res.set_content(call.ctx.metrics.prometheus(*call.ctx.index.snapshot(), call.ctx.ready),
                       "text/plain; version=0.0.4; charset=utf-8");
  return Reply{200, json(), true};
}

Result<Reply> list_collections(Call& call) {
  auto list = call.ctx.index.collections();
  if (!list) return list.error();
  json out = json::array();
  for (const CollectionInfo& c : *list) out.push_back(collection_to_json(c));
  return ok({{"collections", out}});
}

Result<Reply> create_collection(Call& call) {
  Result<RequestBody> body = call.body();
  if (!body) return body.error();
  Result<CollectionRequest> request = parse_collection_request(body->bytes);
  if (!request) return request.error();
  const std::string& name = request->name;
  auto info = call.ctx.index.create_collection(name);
  if (!info) return info.error();
  call.res.set_header("Location", "/v1/collections/" + percent_encode_segment(name));
  return ok(collection_to_json(*info), 201);
}

Result<Reply> get_collection(Call& call) {
  const std::string name = call.segment(1);
  auto info = call.ctx.index.collection(name);
  if (!info) return info.error();
  json out = collection_to_json(*info);
  std::size_t disks = 0, annuli = 0;
  if (const auto c = call.ctx.index.snapshot()->find(name)) {
    for (const ChartSet& s : c->charts) {
      disks += s.disks.size();
      annuli += s.annuli.size();
    }
  }
  out["charts"] = disks + annuli;
  out["disks"] = disks;
  out["annuli"] = annuli;
  return ok(out);
}

Result<Reply> delete_collection(Call& call) {
  auto done = call.ctx.index.delete_collection(call.segment(1));
  if (!done) return done.error();
  return no_content();
}

Result<Reply> list_models(Call& call) {
  const auto offset = int_param(call, "offset", 0, 0, std::numeric_limits<std::int64_t>::max());
  if (!offset) return offset.error();
  const auto limit =
      int_param(call, "limit", call.ctx.limits.default_page, 1, call.ctx.limits.max_page);
  if (!limit) return limit.error();
  std::int64_t total = 0;
  auto models = call.ctx.index.models(call.segment(1), *offset, *limit, &total);
  if (!models) return models.error();
  json results = json::array();
  for (const ModelSummary& m : *models) results.push_back(model_summary_to_json(m));
  return ok({{"results", results}, {"offset", *offset}, {"limit", *limit}, {"total", total}});
}

// POST .../models (id from ?id=, the multipart field "id", the file name, or the content hash)
// and PUT .../models/{id}.
Result<Reply> store_model(Call& call, bool replace) {
  const std::string collection = call.segment(1);
  auto existing = snapshot_collection(call, collection);
  if (!existing) return existing.error();
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  std::string id = replace ? call.segment(2) : field_or_query(call, upload->body, "id");
  if (id.empty()) id = std::filesystem::path(upload->body.filename).stem().string();
  if (id.empty() && !upload->body.bytes.empty()) id = sha256_hex(upload->body.bytes).substr(0, 16);
  if (auto problem = invalid_id_reason(id)) return make_error("invalid_id", *problem);
  const std::string label = field_or_query(call, upload->body, "label");
  if (auto problem = check_label(label)) return *problem;

  double analysis_ms = 0;
  Result<MeshAnalysis> analysis = analyse(call, *upload, &analysis_ms);
  if (!analysis) return analysis.error();
  ModelToStore model{id, label, std::move(upload->body.bytes), upload->format, &*analysis};
  auto summary = call.ctx.index.put_model(collection, model, replace);
  if (!summary) return summary.error();

  const json full = analysis_to_json(*analysis);
  json out = model_summary_to_json(*summary);
  out["format"] = mesh_format_name(upload->format);
  out["repairs"] = full["repairs"];
  out["charts"] = full["charts"];
  out["timings_ms"] = full["timings_ms"];
  call.res.set_header("Location", model_location(collection, id));
  return ok(out, summary->replaced ? 200 : 201);
}

Result<Reply> add_model(Call& call) {
  return store_model(call, false);
}
Result<Reply> put_model(Call& call) {
  return store_model(call, true);
}

Result<Reply> get_model(Call& call) {
  const std::string collection = call.segment(1), id = call.segment(2);
  auto summary = call.ctx.index.model(collection, id);
  if (!summary) return summary.error();
  json out = model_summary_to_json(*summary);
  if (const auto c = call.ctx.index.snapshot()->find(collection)) {
    const int at = snapshot_position(*c, id);
    if (at >= 0) out["charts"] = chart_set_to_json(c->charts[at]);
  }
  return ok(out);
}

Result<Reply> delete_model(Call& call) {
  auto done = call.ctx.index.delete_model(call.segment(1), call.segment(2));
  if (!done) return done.error();
  return no_content();
}

Result<Reply> get_model_mesh(Call& call) {
  const std::string id = call.segment(2);
  auto mesh = call.ctx.index.mesh(call.segment(1), id);
  if (!mesh) return mesh.error();
  const char* extension = mesh_format_name(mesh->format);
  const char* type = mesh->format == MeshFormat::stl   ? "model/stl"
                     : mesh->format == MeshFormat::obj ? "model/obj"
                                                       : "application/octet-stream";
  call.res.status = 200;
  call.res.set_header("Content-Disposition", "attachment; filename*=UTF-8''" +
                                                 percent_encode_segment(id) + "." + extension);
  call.res.set_header("X-Mesh-Format", extension);
  call.res.set_content(std::move(mesh->bytes), type);
  return Reply{200, json(), true};
}

// The stored mesh analysed again, as the page draws it: the cleaned mesh with each triangle's
// chart, the Reeb graph and every chart's signature. `matches_index` says whether the charts are
// the ones the index holds (the same count); they are unless the analysis options changed.
Result<Reply> get_model_charts(Call& call) {
  const std::string collection = call.segment(1), id = call.segment(2);
  auto summary = call.ctx.index.model(collection, id);
  if (!summary) return summary.error();
  auto mesh = call.ctx.index.mesh(collection, id);
  if (!mesh) return mesh.error();
  double analysis_ms = 0;
  auto analysis = analyse_for_request(call.ctx, mesh->bytes, mesh->format, &analysis_ms);
  if (!analysis) return analysis.error();
  json out = analysis_to_json(*analysis);
  out["id"] = id;
  out["label"] = summary->label;
  if (auto refused = add_geometry(out, *analysis, call.ctx.limits.max_geometry_triangles))
    return *refused;
  out["matches_index"] = int(analysis->signature.charts.size()) == summary->charts;
  return ok(out);
}

Result<Reply> similar_models(Call& call) {
  const auto start = Clock::now();
  const auto k = int_param(call, "k", call.ctx.limits.default_k, 1, call.ctx.limits.max_k);
  if (!k) return k.error();
  const std::string id = call.segment(2);
  auto collection = snapshot_collection(call, call.segment(1));
  if (!collection) return collection.error();
  const CollectionSnapshot& c = **collection;
  const int at = snapshot_position(c, id);
  if (at < 0) return make_error("model_not_found", "no model '" + id + "' in '" + c.name + "'");
  const auto ranking_start = Clock::now();
  std::vector<RankedModel> ranked =
      rank_models(c.charts[at], c.charts, int(*k) + 1, call.ctx.distance, call.ctx.ranking_threads);
  std::erase_if(ranked, [at](const RankedModel& r) { return r.index == at; });
  if (ranked.size() > std::size_t(*k)) ranked.resize(*k);
  const double ranking_ms = ms_since(ranking_start);
  return ok({{"results", ranked_to_json(ranked, c)},
             {"query",
              {{"id", id},
               {"label", c.labels[at]},
               {"charts", c.charts[at].size()},
               {"disks", c.charts[at].disks.size()},
               {"annuli", c.charts[at].annuli.size()}}},
             {"timings_ms", {{"ranking", ranking_ms}, {"total", ms_since(start)}}}});
}

Result<Reply> search(Call& call) {
  const auto start = Clock::now();
  const auto k = int_param(call, "k", call.ctx.limits.default_k, 1, call.ctx.limits.max_k);
  if (!k) return k.error();
  if (auto collection = snapshot_collection(call, call.segment(1)); !collection)
    return collection.error();
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  double analysis_ms = 0;
  Result<MeshAnalysis> analysis = analyse(call, *upload, &analysis_ms);
  if (!analysis) return analysis.error();
  const ChartSet query = chart_set(analysis->signature);
  // The snapshot at ranking time: a write during the analysis is seen, never half of one.
  auto collection = snapshot_collection(call, call.segment(1));
  if (!collection) return collection.error();
  const auto ranking_start = Clock::now();
  const std::vector<RankedModel> ranked = rank_models(query, (*collection)->charts, int(*k),
                                                      call.ctx.distance, call.ctx.ranking_threads);
  const double ranking_ms = ms_since(ranking_start);
  json query_json = query_to_json(*analysis, query);
  query_json["format"] = mesh_format_name(upload->format);
  if (wants_geometry(call))
    if (auto refused = add_geometry(query_json, *analysis, call.ctx.limits.max_geometry_triangles))
      return *refused;
  return ok({{"results", ranked_to_json(ranked, **collection)},
             {"query", query_json},
             {"timings_ms",
              {{"analysis", analysis_ms}, {"ranking", ranking_ms}, {"total", ms_since(start)}}}});
}

Result<Reply> signatures(Call& call) {
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  double analysis_ms = 0;
  Result<MeshAnalysis> analysis = analyse(call, *upload, &analysis_ms);
  if (!analysis) return analysis.error();
  json out = analysis_to_json(*analysis);
  out["format"] = mesh_format_name(upload->format);
  if (wants_geometry(call))
    if (auto refused = add_geometry(out, *analysis, call.ctx.limits.max_geometry_triangles))
      return *refused;
  return ok(out);
}

Result<Reply> send_web_file(Call& call, const std::string& name) {
  Result<WebFile> file = read_web_file(call.ctx.web_root, name);
  if (!file) return file.error();
  call.res.status = 200;
  call.res.set_header("Cache-Control", "no-cache");
  set_uncompressed_content(call.res, std::move(file->bytes), file->content_type.c_str());
  return Reply{200, json(), true};
}

Result<Reply> web_page(Call& call) {
  return send_web_file(call, "index.html");
}

Result<Reply> web_file(Call& call) {
  return send_web_file(call, call.segment(1));
}

// A file descriptor closed with the last copy of the content provider that reads it.
struct OpenFile {
  int fd = -1;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

Result<Reply> snapshot(Call& call) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path copy = snapshot_copy_path(call.ctx.db_path, counter.fetch_add(1));
  std::error_code ignored;
  std::filesystem::remove(copy, ignored);
  auto written = call.ctx.index.write_copy(copy.string());
  if (!written) {
    std::filesystem::remove(copy, ignored);
    return written.error();
  }
  auto file = std::make_shared<OpenFile>();
  file->fd = ::open(copy.c_str(), O_RDONLY | O_CLOEXEC);
  // Unlinked at once: the open descriptor keeps the data until the response is sent, and
  // nothing is left behind whatever happens to the connection.
  std::filesystem::remove(copy, ignored);
  struct stat info {};
  if (file->fd < 0 || ::fstat(file->fd, &info) != 0)
    return make_error("io_error", "cannot read back the snapshot copy");
  call.res.status = 200;
  call.res.set_header("Content-Disposition", "attachment; filename=\"reebdex-snapshot.sqlite3\"");
  call.res.set_content_provider(
      std::size_t(info.st_size), "application/vnd.sqlite3",
      [file](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
        std::array<char, 1 << 16> buffer;
        const ssize_t n =
            ::pread(file->fd, buffer.data(), std::min(length, buffer.size()), off_t(offset));
        if (n <= 0) return false;
        return sink.write(buffer.data(), std::size_t(n));
      });
  return Reply{200, json(), true};
}

Handler handler_for(RouteId id) {
  switch (id) {
    case RouteId::health:
      return health;
    case RouteId::ready:
      return ready;
    case RouteId::metrics:
      return metrics;
    case RouteId::list_collections:
      return list_collections;
    case RouteId::create_collection:
      return create_collection;
    case RouteId::get_collection:
      return get_collection;
    case RouteId::delete_collection:
      return delete_collection;
    case RouteId::list_models:
      return list_models;
    case RouteId::add_model:
      return add_model;
    case RouteId::get_model:
      return get_model;
    case RouteId::put_model:
      return put_model;
    case RouteId::delete_model:
      return delete_model;
    case RouteId::get_model_mesh:
      return get_model_mesh;
    case RouteId::get_model_charts:
      return get_model_charts;
    case RouteId::similar_models:
      return similar_models;
    case RouteId::search:
      return search;
    case RouteId::signatures:
      return signatures;
    case RouteId::snapshot:
      return snapshot;
    case RouteId::web_page:
      return web_page;
    case RouteId::web_file:
      return web_file;
  }
  return nullptr;
}

// ---- the common path of every routed request ----

void run(ApiContext& ctx, const RouteSpec& spec, Handler handler, const httplib::Request& req,
         httplib::Response& res, const httplib::ContentReader* reader) {
  begin_request();
  t_request.route = &spec;
  Call call{ctx, req, res, reader};
  Result<Reply> reply = [&]() -> Result<Reply> {
    if (auto refused = ctx.keys.check(spec.access, req.get_header_value("Authorization")))
      return *refused;
    if (target_has_encoded_slash(req.target)) return encoded_slash_error();
    if (auto repeated = repeated_parameter(req))
      return make_error("invalid_parameter",
                        "the query parameter " + *repeated + " is given more than once");
    try {
      return handler(call);
    } catch (const std::bad_alloc&) {
      return make_error("out_of_memory", "not enough memory for this request");
    } catch (const std::exception& e) {
      if (ctx.log) ctx.log(std::string("internal error: ") + e.what());
      return make_error("internal_error", "an unexpected error occurred");
    }
  }();
  if (reader && !call.body_read) {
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
    : index(index_), db_path(std::move(db_path_)) {
  if (concurrent_analyses <= 0)
    concurrent_analyses = int(std::max(1u, std::thread::hardware_concurrency()));
  analysis_slots = std::make_unique<AdmissionQueue>(concurrent_analyses);
}

void install_routes(httplib::Server& server, ApiContext& ctx) {
  for (const RouteSpec& spec : kRoutes) {
    const std::string pattern = route_regex(spec.path);
    const Handler handler = handler_for(spec.id);
    const RouteSpec* s = &spec;
    if (spec.method == "GET") {
      server.Get(pattern, [&ctx, s, handler](const httplib::Request& req, httplib::Response& res) {
        run(ctx, *s, handler, req, res, nullptr);
      });
      continue;
    }
    auto with_body = [&ctx, s, handler](const httplib::Request& req, httplib::Response& res,
                                        const httplib::ContentReader& reader) {
      run(ctx, *s, handler, req, res, &reader);
    };
    if (spec.method == "POST")
      server.Post(pattern, with_body);
    else if (spec.method == "PUT")
      server.Put(pattern, with_body);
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
      // for a route, so answer here: 404/405 without a route, 411 for a route that needs a body;
      // the others (POST /v1/snapshot) go on with an empty body.
      const RouteSpec* spec = find_route(req.method, req.path);
      if (!spec) {
        answer_unrouted(ctx, req, res, 404);
        res.set_header("Connection", "close");
        return R::Handled;
      }
      if (spec->body) {
        t_request.route = spec;
        send_error(ctx, res,
                   make_error("length_required",
                              "send the body with a Content-Length or Transfer-Encoding: chunked"));
        res.set_header("Connection", "close");
        return R::Handled;
      }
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

  // "Expect: 100-continue": refuse a missing key or a too large body before the client sends it.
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
          if (auto refused = ctx.keys.check(spec->access, req.get_header_value("Authorization"))) {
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
