// Reading request bodies within limits (docs/api.md, Bodies: cpp-httplib 0.11 enforces its payload
// limit only for bodies with a Content-Length). Every body is read through a content reader that
// counts the bytes it is handed, after chunked decoding and after gzip/deflate/brotli
// decompression, so that a chunked upload or a compression bomb stops at the same limit as a plain
// one.
#pragma once

#include <httplib.h>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/reading/mesh_format.h"

namespace reebdex {

struct BodyLimits {
  std::size_t max_bytes = std::size_t(64) << 20;
  // Past the limit, up to this many more bytes are read and dropped before answering 413, so
  // that a client still sending gets its answer instead of a reset connection. Beyond that the
  // connection is closed.
  std::size_t drain_bytes = std::size_t(8) << 20;
  std::size_t max_parts = 16;              // multipart parts
  std::size_t max_field_bytes = 64 << 10;  // a multipart field other than the mesh
  // An import's body: every part named "mesh" kept, in order, in RequestBody::meshes.
  bool many_meshes = false;
};

struct BodyPart {
  std::string filename, content_type, bytes;
};

struct RequestBody {
  std::string bytes;         // the raw body, or the multipart part named "mesh"
  std::string filename;      // the multipart part's file name, if any
  std::string content_type;  // the part's Content-Type, or the request's
  // With BodyLimits::many_meshes: every "mesh" part, in order (bytes and filename stay empty).
  std::vector<BodyPart> meshes;
  // The multipart fields "id", "label", "payload", "format", "filename", "ids" and "labels", if
  // sent.
  std::map<std::string, std::string> fields;
  // Every other multipart part, by its file name (its part name if it has none): a .gltf's
  // buffers, sent beside it (read_upload embeds them).
  std::map<std::string, std::string> files;
  bool multipart = false;
};

// Whether the request announces a body: a Content-Length or Transfer-Encoding: chunked. Without
// either a request has no body (RFC 9112 §6.3); cpp-httplib 0.11 would instead read until the
// connection closes, so such requests are never handed to its reader.
bool declares_body(const httplib::Request& request);

// What makes a body unreadable from the headers alone, checked before any of it is read: a
// Content-Length that is not a decimal number ("bad_request"; cpp-httplib would take "12abc" as
// 12), or a Content-Encoding other than gzip, deflate, br or identity ("unsupported_media_type";
// cpp-httplib would hand such bytes on still encoded).
std::optional<Error> body_header_error(const httplib::Request& request);

// Reads the whole body (empty when none is declared). Errors: "body_too_large" (413),
// "unsupported_media_type" (an unknown Content-Encoding, 415), "mesh_missing" (multipart without a
// "mesh" part), "bad_request" (a malformed chunked, multipart or compressed body, or a connection
// that ended early). When the body could not be read to its end, the response is marked
// `Connection: close`.
Result<RequestBody> read_request_body(const httplib::Request& request, httplib::Response& response,
                                      const httplib::ContentReader& reader,
                                      const BodyLimits& limits);

// Reads and drops a body nobody wants (after a refused key, say), up to drain_bytes; past that,
// marks the response `Connection: close`.
void drain_request_body(const httplib::Request& request, httplib::Response& response,
                        const httplib::ContentReader& reader, const BodyLimits& limits);

// The mesh format a Content-Type names ("model/stl", "model/obj", "application/ply", ...), or
// MeshFormat::unknown for generic or other types.
MeshFormat mesh_format_from_content_type(std::string_view content_type);

// The format of an uploaded mesh, from the first of: an explicit format name (?format= or the
// multipart field), the file name's extension (the part's, or ?filename=), the Content-Type, the
// bytes themselves. "mesh_format_unknown" (415) when none says.
Result<MeshFormat> choose_mesh_format(std::string_view format_name, std::string_view filename,
                                      std::string_view content_type, std::string_view bytes);

}  // namespace reebdex
