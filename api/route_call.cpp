#include "api/route_call.h"

#include <algorithm>
#include <charconv>
#include <memory>

#include "api/error_status.h"
#include "api/json_text.h"
#include "api/signature_json.h"
#include "api/url_text.h"
#include "core/reading/gltf_buffers.h"

namespace reebdex {

using nlohmann::json;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

namespace {

// Bodies from this size on are sent as they are, never compressed: cpp-httplib (as Debian builds
// it) answers "Accept-Encoding: br", which every browser sends, with brotli at quality 11, about
// 3 s for a 500 kB model geometry or the page's script on this machine. Smaller bodies are left to
// cpp-httplib as before.
constexpr std::size_t kUncompressedFrom = 64 << 10;

}  // namespace

void set_uncompressed_content(httplib::Response& res, std::string body, const char* type) {
  set_uncompressed_content(res, std::make_shared<const std::string>(std::move(body)), type);
}

void set_uncompressed_content(httplib::Response& res, std::shared_ptr<const std::string> bytes,
                              const char* type) {
  res.set_content_provider(
      bytes->size(), type,
      [bytes](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
        return sink.write(bytes->data() + offset, length);
      });
}

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  // Made in place: GCC 12 takes a move of a string known to be 64 KiB or more for a move out of
  // its small buffer (-Warray-bounds, a false positive).
  auto text = std::make_shared<const std::string>(json_text(body));
  if (text->size() >= kUncompressedFrom)
    set_uncompressed_content(res, std::move(text), "application/json");
  else
    res.set_content(*text, "application/json");
}

void send_error(ApiContext& ctx, httplib::Response& res, const Error& error) {
  const int status = http_status_for(error);
  send_json(res, status, error_to_json(error));
  if (status == 401) res.set_header("WWW-Authenticate", "Bearer");
  // Every 503 is a passing state (overloaded, busy, not ready yet), as the head refusals' are.
  if (status == 503) res.set_header("Retry-After", "1");
  ctx.metrics.record_error(error.code);
}

Error encoded_slash_error() {
  return make_error("invalid_path",
                    "a path segment may not contain an encoded '/' (%2F): collection names and "
                    "model ids cannot contain '/'");
}

Reply ok(json body, int status) {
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

std::string model_location(const std::string& collection, const std::string& id) {
  return "/v1/collections/" + percent_encode_segment(collection) + "/models/" +
         percent_encode_segment(id);
}

// ---- uploads and analysis ----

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
  // A .gltf's buffers sent as other parts are embedded, so that what is stored reads alone.
  if (upload.format == MeshFormat::gltf && !upload.body.files.empty()) {
    const auto& files = upload.body.files;
    Result<std::string> embedded =
        embed_gltf_buffers(upload.body.bytes, [&](const std::string& uri) -> Result<std::string> {
          const auto part = files.find(uri);
          if (part == files.end())
            return make_error("mesh_buffer_missing",
                              "the glTF buffer \"" + uri +
                                  "\" is not among the parts of the upload (send it as a part "
                                  "whose file name is the uri)");
          return part->second;
        });
    if (!embedded) return embedded.error();
    upload.body.bytes = std::move(*embedded);
  }
  return upload;
}

// ?geometry=1 (or true): the answer also holds the analysed mesh with its per-face charts.
bool flag_param(const Call& call, const char* name) {
  const std::string value = call.query(name);
  return value == "1" || value == "true";
}

bool wants_geometry(const Call& call) {
  return flag_param(call, "geometry");
}

}  // namespace reebdex
