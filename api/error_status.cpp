#include "api/error_status.h"

#include <utility>

namespace reebdex {
namespace {

struct CodeStatus {
  std::string_view code;
  int status;
};

// Keep in step with api/openapi.yaml (components/responses/Error).
// A plain array: its size follows the list, so adding a code never means counting.
constexpr CodeStatus kTable[] = {
    // The request itself is malformed.
    {"bad_request", 400},
    {"invalid_json", 400},
    {"invalid_parameter", 400},
    {"invalid_name", 400},
    {"invalid_id", 400},
    {"invalid_path", 400},
    {"invalid_setting", 400},
    {"invalid_payload", 400},
    {"mesh_missing", 400},
    {"mesh_empty", 400},
    {"mesh_parse_error", 400},
    {"mesh_truncated", 400},
    {"mesh_coordinates_not_finite", 400},
    {"mesh_index_out_of_range", 400},
    // The contained reader of the asset formats crashed on the file (core/reading/asset_reader.h).
    {"mesh_reader_crashed", 400},
    // Keys.
    {"unauthorized", 401},
    {"forbidden", 403},
    {"host_not_allowed", 403},
    {"origin_not_allowed", 403},
    {"read_only", 403},
    // Nothing there.
    {"not_found", 404},
    {"collection_not_found", 404},
    {"model_not_found", 404},
    {"alias_not_found", 404},
    {"thumbnail_missing", 404},
    {"task_not_found", 404},
    {"web_page_not_built", 404},
    {"web_file_not_found", 404},
    {"method_not_allowed", 405},
    {"request_timeout", 408},
    // Already there.
    {"collection_exists", 409},
    {"model_exists", 409},
    // An alias and a collection of one name; a collection still pointed at by an alias.
    {"name_in_use", 409},
    {"collection_aliased", 409},
    // The collection's settings: changed under a write, being changed, or other than asked.
    {"settings_changed", 409},
    {"collection_replaced", 409},
    {"reindex_running", 409},
    {"settings_differ", 409},
    // Body limits.
    {"length_required", 411},
    {"body_too_large", 413},
    {"uri_too_long", 414},
    {"mesh_format_unknown", 415},
    {"unsupported_media_type", 415},
    {"headers_too_large", 431},
    // A well-formed mesh that reebdex refuses to index.
    {"mesh_too_many_vertices", 422},
    {"mesh_too_many_faces", 422},
    {"mesh_not_manifold", 422},
    {"mesh_not_orientable", 422},
    {"mesh_open", 422},
    {"mesh_no_area", 422},
    {"mesh_no_faces", 422},
    {"mesh_buffer_missing", 422},
    {"mesh_external_reference", 422},
    {"mesh_expansion_limit", 422},
    {"mesh_reader_limit", 422},
    {"mesh_too_coarse", 422},
    {"part_too_complex", 422},
    // The Laplace-Beltrami spectrum of a well-formed mesh could not be computed (the solver did
    // not converge, too few vertices for the eigenvalues asked): the mesh's, not the server's.
    {"spectrum_failed", 422},
    // The panoramic views of a well-formed mesh could not be made (no pose to align it by, or
    // the ray caster could not start on it): the mesh's, as the spectrum's failure is.
    {"rigid_descriptor_failed", 422},
    {"reeb_graph_inconsistent", 422},
    {"reeb_loops_mismatch", 422},
    {"reeb_chart_topology", 422},
    {"geometry_too_large", 422},
    {"reindex_failed", 422},
    // The client closed its connection during the analysis: no one reads this answer; nginx's
    // 499 keeps it out of the 5xx that mean trouble on the server's side.
    {"analysis_cancelled", 499},
    // The server's side.
    {"internal_error", 500},
    // The asset formats' reader executable is not installed (core/reading/reader_location.h).
    {"reader_missing", 500},
    {"transfer_encoding_unsupported", 501},
    {"io_error", 500},
    {"storage_error", 500},
    {"storage_corrupt", 500},
    // A stored model's rows that cannot be read (docs/storage.md, Damage).
    {"model_damaged", 500},
    {"storage_foreign", 500},
    {"storage_stale_wal", 500},
    {"storage_outdated", 500},
    {"index_not_found", 500},
    {"out_of_memory", 503},
    {"analysis_timeout", 503},
    {"not_ready", 503},
    {"storage_busy", 503},
    {"imports_busy", 503},
    // The workers that requests without a key may hold are all taken (api/request_workers.h).
    {"unauthenticated_busy", 503},
    // As many keyed requests wait for a worker as may (api/request_workers.h).
    {"workers_busy", 503},
    // As many searches wait for a place as may (catalog/search_admission.h).
    {"overloaded", 503},
    {"reindex_contended", 503},
    {"http_version_not_supported", 505},
    {"storage_full", 507},
};

}  // namespace

int http_status_for(std::string_view code) {
  for (const CodeStatus& e : kTable)
    if (e.code == code) return e.status;
  if (code.starts_with("mesh_") || code.starts_with("reeb_")) return 422;
  return 500;
}

const char* error_code_for_status(int status) {
  switch (status) {
    case 400:
      return "bad_request";
    case 401:
      return "unauthorized";
    case 403:
      return "forbidden";
    case 404:
      return "not_found";
    case 405:
      return "method_not_allowed";
    case 411:
      return "length_required";
    case 413:
      return "body_too_large";
    case 414:
      return "uri_too_long";
    case 415:
      return "unsupported_media_type";
    case 503:
      return "not_ready";
    default:
      return status >= 500 ? "internal_error" : "bad_request";
  }
}

}  // namespace reebdex
