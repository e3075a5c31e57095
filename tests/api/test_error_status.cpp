// The one table from error codes to HTTP statuses (api/error_status.cpp).
#include <gtest/gtest.h>

#include "api/error_status.h"

namespace {

using reebdex::http_status_for;

TEST(ErrorStatus, EveryFamilyHasItsStatus) {
  for (const char* code :
       {"bad_request", "invalid_json", "invalid_parameter", "invalid_name", "invalid_id",
        "invalid_path", "mesh_missing", "mesh_empty", "mesh_parse_error", "mesh_truncated",
        "mesh_coordinates_not_finite", "mesh_index_out_of_range"})
    EXPECT_EQ(http_status_for(code), 400) << code;
  EXPECT_EQ(http_status_for("unauthorized"), 401);
  EXPECT_EQ(http_status_for("forbidden"), 403);
  for (const char* code : {"not_found", "collection_not_found", "model_not_found"})
    EXPECT_EQ(http_status_for(code), 404) << code;
  EXPECT_EQ(http_status_for("method_not_allowed"), 405);
  EXPECT_EQ(http_status_for("collection_exists"), 409);
  EXPECT_EQ(http_status_for("model_exists"), 409);
  EXPECT_EQ(http_status_for("length_required"), 411);
  EXPECT_EQ(http_status_for("body_too_large"), 413);
  EXPECT_EQ(http_status_for("mesh_format_unknown"), 415);
  EXPECT_EQ(http_status_for("unsupported_media_type"), 415);
  for (const char* code : {"mesh_too_many_vertices", "mesh_too_many_faces", "mesh_not_manifold",
                           "mesh_not_orientable", "mesh_open", "mesh_no_area", "mesh_too_coarse",
                           "reeb_graph_inconsistent", "reeb_loops_mismatch", "reeb_chart_topology"})
    EXPECT_EQ(http_status_for(code), 422) << code;
  for (const char* code : {"internal_error", "io_error", "storage_error", "storage_corrupt"})
    EXPECT_EQ(http_status_for(code), 500) << code;
  for (const char* code : {"out_of_memory", "not_ready", "storage_busy"})
    EXPECT_EQ(http_status_for(code), 503) << code;
  EXPECT_EQ(http_status_for("storage_full"), 507);
}

// Issue 10: an analysis over --max-analysis-seconds is "try later" (503), like out_of_memory; a
// geometry over the bound is the request's (422); a client that left gets nginx's 499, not a 5xx.
TEST(ErrorStatus, AnalysisLimitsHaveTheirStatuses) {
  EXPECT_EQ(http_status_for("analysis_timeout"), 503);
  EXPECT_EQ(http_status_for("geometry_too_large"), 422);
  EXPECT_EQ(http_status_for("analysis_cancelled"), 499);
  // Issue 13: a mesh whose spectrum cannot be computed is refused as unprocessable, not a 500.
  EXPECT_EQ(http_status_for("spectrum_failed"), 422);
  // And one whose panoramic views cannot be made.
  EXPECT_EQ(http_status_for("rigid_descriptor_failed"), 422);
}

// Issue 12: a file that crashes the contained reader is the request's fault (400); the asset
// formats' refusals of well-formed files are 422.
TEST(ErrorStatus, AssetReaderCodesHaveTheirStatuses) {
  EXPECT_EQ(http_status_for("mesh_reader_crashed"), 400);
  // The reader executable missing is the server's fault, never the file's.
  EXPECT_EQ(http_status_for("reader_missing"), 500);
  for (const char* code : {"mesh_no_faces", "mesh_buffer_missing", "mesh_reader_limit"})
    EXPECT_EQ(http_status_for(code), 422) << code;
}

TEST(ErrorStatus, UnknownCodesFallBackByFamily) {
  EXPECT_EQ(http_status_for("mesh_something_new"), 422);
  EXPECT_EQ(http_status_for("reeb_something_new"), 422);
  EXPECT_EQ(http_status_for("whatever"), 500);
  EXPECT_EQ(http_status_for(reebdex::make_error("model_exists", "m")), 409);
}

TEST(ErrorStatus, LibraryStatusesGetCodesThatMapBack) {
  for (int status : {400, 401, 403, 404, 405, 411, 413, 414, 415, 500})
    EXPECT_EQ(http_status_for(reebdex::error_code_for_status(status)), status) << status;
  EXPECT_STREQ(reebdex::error_code_for_status(502), "internal_error");
}

}  // namespace
