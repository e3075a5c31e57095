#include "api/request_body.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace reebdex {
namespace {

// Counts what the reader hands over; past the limit, drops up to drain_bytes more, then stops.
class ByteBudget {
 public:
  explicit ByteBudget(const BodyLimits& limits) : limits_(limits) {}

  // False when reading should stop. `keep` tells whether the bytes may still be kept.
  bool take(std::size_t n, bool* keep) {
    total_ += n;
    if (total_ <= limits_.max_bytes) {
      *keep = true;
      return true;
    }
    *keep = false;
    exceeded_ = true;
    return total_ - limits_.max_bytes <= limits_.drain_bytes;
  }
  bool exceeded() const { return exceeded_; }

 private:
  const BodyLimits& limits_;
  std::size_t total_ = 0;
  bool exceeded_ = false;
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string human_bytes(std::size_t n) {
  if (n % (1 << 20) == 0) return std::to_string(n >> 20) + " MiB";
  if (n % (1 << 10) == 0) return std::to_string(n >> 10) + " KiB";
  return std::to_string(n) + " bytes";
}

// The multipart fields kept besides "mesh"; other parts are read and dropped.
bool is_field(std::string_view name) {
  return name == "id" || name == "label" || name == "payload" || name == "format" ||
         name == "filename" || name == "ids" || name == "labels";
}

Error too_large(const BodyLimits& limits) {
  return make_error("body_too_large", "the request body is larger than the limit of " +
                                          human_bytes(limits.max_bytes) + " (after decompression)");
}

Error read_failure(const httplib::Response& response) {
  if (response.status == 415)
    return make_error("unsupported_media_type",
                      "unsupported Content-Encoding: use gzip, deflate, br or none");
  return make_error("bad_request",
                    "the body could not be read: malformed chunked, multipart or compressed "
                    "encoding, or the connection ended early");
}

}  // namespace

bool declares_body(const httplib::Request& request) {
  if (request.has_header("Content-Length")) return true;
  return lower(request.get_header_value("Transfer-Encoding")).find("chunked") != std::string::npos;
}

std::optional<Error> body_header_error(const httplib::Request& request) {
  if (request.has_header("Content-Length")) {
    const std::string length = request.get_header_value("Content-Length");
    if (length.empty() || length.size() > 19 ||
        length.find_first_not_of("0123456789") != std::string::npos)
      return make_error("bad_request", "Content-Length must be a decimal byte count");
  }
  const std::string encoding = request.get_header_value("Content-Encoding");
  if (!encoding.empty() && encoding != "identity" && encoding != "gzip" && encoding != "deflate" &&
      encoding != "br")
    return make_error("unsupported_media_type",
                      "unsupported Content-Encoding: use gzip, deflate, br or none");
  return std::nullopt;
}

Result<RequestBody> read_request_body(const httplib::Request& request, httplib::Response& response,
                                      const httplib::ContentReader& reader,
                                      const BodyLimits& limits) {
  RequestBody body;
  body.content_type = request.get_header_value("Content-Type");
  if (!declares_body(request)) return body;
  ByteBudget budget(limits);
  bool read_ok = false;
  bool too_many_parts = false;
  std::string field_too_long, field_repeated;
  if (request.is_multipart_form_data()) {
    body.multipart = true;
    std::size_t parts = 0;
    std::string current;                  // the name of the part being received
    std::string* current_file = nullptr;  // where a part other than the mesh and fields goes
    bool have_mesh = false;
    read_ok = reader(
        [&](const httplib::MultipartFormData& part) {
          if (++parts > limits.max_parts) {
            too_many_parts = true;
            return false;
          }
          current = part.name;
          current_file = nullptr;
          // A second part of a name would be appended to the first (two meshes stored as one
          // file, two ids as one): refused, as is any ambiguity about what was meant.
          if ((current == "mesh" && have_mesh && !limits.many_meshes) ||
              (is_field(current) && body.fields.count(current))) {
            field_repeated = current;
            return false;
          }
          if (current == "mesh" && limits.many_meshes) {
            have_mesh = true;
            body.meshes.push_back({part.filename, part.content_type, {}});
          } else if (current == "mesh") {
            have_mesh = true;
            body.filename = part.filename;
            body.content_type = part.content_type;
          } else if (is_field(current)) {
            body.fields[current];
          } else {
            // A repeated name keeps its first part (any use of it is then ambiguous anyway).
            const std::string& key = part.filename.empty() ? part.name : part.filename;
            if (!body.files.count(key)) current_file = &body.files[key];
          }
          return true;
        },
        [&](const char* data, std::size_t n) {
          bool keep = false;
          if (!budget.take(n, &keep)) return false;
          if (!keep) return true;
          if (current == "mesh" && limits.many_meshes) {
            body.meshes.back().bytes.append(data, n);
          } else if (current == "mesh") {
            body.bytes.append(data, n);
          } else if (auto field = body.fields.find(current); field != body.fields.end()) {
            if (field->second.size() + n > limits.max_field_bytes) {
              field_too_long = current;
              return false;
            }
            field->second.append(data, n);
          } else if (current_file) {
            current_file->append(data, n);
          }
          return true;
        });
    if (!field_repeated.empty()) {
      response.set_header("Connection", "close");
      return make_error("bad_request", "the multipart body has more than one part named \"" +
                                           field_repeated + "\"");
    }
    if (read_ok && !budget.exceeded() && !have_mesh) {
      return make_error("mesh_missing",
                        "the multipart body has no part named \"mesh\" holding the mesh file");
    }
  } else {
    read_ok = reader([&](const char* data, std::size_t n) {
      bool keep = false;
      if (!budget.take(n, &keep)) return false;
      if (keep) body.bytes.append(data, n);
      return true;
    });
  }
  if (!read_ok) response.set_header("Connection", "close");
  if (budget.exceeded() || response.status == 413) return too_large(limits);
  if (too_many_parts)
    return make_error("bad_request", "more than " + std::to_string(limits.max_parts) +
                                         " parts in the multipart body");
  if (!field_too_long.empty())
    return make_error("bad_request", "the multipart field \"" + field_too_long +
                                         "\" is longer than " +
                                         human_bytes(limits.max_field_bytes));
  if (!read_ok) return read_failure(response);
  return body;
}

void drain_request_body(const httplib::Request& request, httplib::Response& response,
                        const httplib::ContentReader& reader, const BodyLimits& limits) {
  if (!declares_body(request)) return;
  BodyLimits drain = limits;
  drain.max_bytes = 0;
  ByteBudget budget(drain);
  auto count = [&](const char*, std::size_t n) {
    bool keep = false;
    return budget.take(n, &keep);
  };
  bool ok = false;
  if (request.is_multipart_form_data())
    ok = reader([](const httplib::MultipartFormData&) { return true; }, count);
  else
    ok = reader(count);
  if (!ok) response.set_header("Connection", "close");
}

MeshFormat mesh_format_from_content_type(std::string_view content_type) {
  std::string type = lower(content_type.substr(0, content_type.find(';')));
  while (!type.empty() && type.back() == ' ') type.pop_back();
  static const std::array<std::pair<std::string_view, MeshFormat>, 22> kTypes{{
      {"model/stl", MeshFormat::stl},
      {"model/x.stl-ascii", MeshFormat::stl},
      {"model/x.stl-binary", MeshFormat::stl},
      {"application/sla", MeshFormat::stl},
      {"application/vnd.ms-pki.stl", MeshFormat::stl},
      {"application/x-stl", MeshFormat::stl},
      {"model/obj", MeshFormat::obj},
      {"text/prs.wavefront-obj", MeshFormat::obj},
      {"application/x-tgif", MeshFormat::obj},
      {"model/ply", MeshFormat::ply},
      {"application/ply", MeshFormat::ply},
      {"model/x-ply", MeshFormat::ply},
      {"application/x-ply", MeshFormat::ply},
      {"model/off", MeshFormat::off},
      {"model/x-off", MeshFormat::off},
      {"application/x-off", MeshFormat::off},
      {"model/gltf-binary", MeshFormat::glb},
      {"model/gltf+json", MeshFormat::gltf},
      {"model/3mf", MeshFormat::threemf},
      {"application/vnd.ms-package.3dmanufacturing-3dmodel+xml", MeshFormat::threemf},
      {"model/vnd.collada+xml", MeshFormat::dae},
      {"application/vnd.autodesk.fbx", MeshFormat::fbx},
  }};
  for (const auto& [name, format] : kTypes)
    if (type == name) return format;
  return MeshFormat::unknown;
}

Result<MeshFormat> choose_mesh_format(std::string_view format_name, std::string_view filename,
                                      std::string_view content_type, std::string_view bytes) {
  if (!format_name.empty()) {
    const MeshFormat f = mesh_format_from_name(format_name);
    if (f == MeshFormat::unknown)
      return make_error("mesh_format_unknown",
                        "unknown format '" + std::string(format_name) +
                            "': use off, obj, ply, stl, gltf, glb, 3mf, dae or fbx");
    return f;
  }
  if (!filename.empty()) {
    const MeshFormat f = mesh_format_from_name(filename);
    if (f != MeshFormat::unknown) return f;
  }
  if (const MeshFormat f = mesh_format_from_content_type(content_type); f != MeshFormat::unknown)
    return f;
  if (const MeshFormat f = sniff_mesh_format(bytes); f != MeshFormat::unknown) return f;
  if (bytes.empty()) return make_error("mesh_missing", "the request has no mesh in its body");
  return make_error(
      "mesh_format_unknown",
      "the mesh format is neither given (?format=off|obj|ply|stl|gltf|glb|3mf|dae|fbx, a file "
      "name, a Content-Type) nor recognisable from the content");
}

}  // namespace reebdex
