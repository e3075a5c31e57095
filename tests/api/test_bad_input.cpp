// Bad input through the HTTP API of the real daemon, table-driven: every case is sent over a
// plain socket (so that lying headers and hand-made bodies go out as written), and for each one
// the test checks the status and the JSON error code, that the daemon still answers /health, and
// that the index reads back exactly as before (every collection, every model's summary and
// stored mesh). Cases that must be accepted (repairable meshes, odd but valid names) are in their
// own table: 201, and the index changes by that one model or collection only.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "api/url_text.h"
#include "core/mesh/mesh_writing.h"
#include "support/daemon_process.h"
#include "support/damaged_meshes.h"
#include "support/hostile_bodies.h"
#include "support/index_fingerprint.h"
#include "support/mesh_encodings.h"
#include "support/raw_http.h"
#include "support/shapes.h"

namespace {

using nlohmann::json;
using reebdex::TriangleMesh;
using reebdex::testing::Daemon;
using reebdex::testing::raw_exchange;
using reebdex::testing::RawResponse;
namespace fs = std::filesystem;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
const std::string kAdminKey = "bad-input-admin-key-5f1c0e";
const std::string kSearchKey = "bad-input-search-key-93ab7d";
constexpr std::size_t kMaxBody = 1 << 20;  // the daemon's --max-body

using Headers = std::vector<std::pair<std::string, std::string>>;

// One request as it goes on the wire. Content-Length is added from the body unless a header
// sets it (or Transfer-Encoding) already.
struct Request {
  std::string method, target;
  Headers headers;
  std::string body;
  bool add_length = true;  // false: send no Content-Length at all
};

struct Case {
  std::string name;
  Request request;
  int status;
  std::string code;
};

bool has_header(const Headers& headers, const std::string& name) {
  for (const auto& [key, value] : headers)
    if (key == name) return true;
  return false;
}

std::string wire(const Request& r) {
  std::string out = r.method + " " + r.target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" +
                    "Authorization: Bearer " + kAdminKey + "\r\nConnection: close\r\n";
  for (const auto& [key, value] : r.headers) out += key + ": " + value + "\r\n";
  if (r.add_length && !has_header(r.headers, "Content-Length") &&
      !has_header(r.headers, "Transfer-Encoding") && (r.method == "POST" || r.method == "PUT"))
    out += "Content-Length: " + std::to_string(r.body.size()) + "\r\n";
  return out + "\r\n" + r.body;
}

Request post(const std::string& target, std::string body, Headers headers = {}) {
  return {"POST", target, std::move(headers), std::move(body)};
}
Request put(const std::string& target, std::string body) {
  return {"PUT", target, {}, std::move(body)};
}
Request add_model(const std::string& format, std::string body) {
  return post("/v1/collections/zoo/models?id=new&format=" + format, std::move(body));
}
Request create_collection(const json& body) {
  return post("/v1/collections", body.dump(), {{"Content-Type", "application/json"}});
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_code(const std::string& body) {
  const json j = json::parse(body, nullptr, false);
  if (!j.is_object() || !j.contains("error") || !j["error"].contains("message"))
    return "(not a JSON error: " + body.substr(0, 200) + ")";
  return j["error"]["code"];
}

// `bytes` with the first occurrence of `from` after `after` replaced by `to`.
std::string garbled(std::string bytes, const std::string& from, const std::string& to,
                    std::size_t after = 0) {
  const std::size_t at = bytes.find(from, after);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) bytes.replace(at, from.size(), to);
  return bytes;
}

// ---- the tables ----

// Refused input, per format and per edge of HTTP. The index must not change.
std::vector<Case> refused_cases() {
  using namespace reebdex::testing;
  const TriangleMesh mesh = capsule();
  const std::string off = reebdex::off_text(mesh), obj = obj_text(mesh), ply = ply_ascii(mesh),
                    plyb = ply_binary(mesh), stl = stl_ascii(mesh), stlb = stl_binary(mesh);
  const std::string junk = binary_junk(4000);
  const std::string nan_off = with_line(off, 2, "nan 0 0");
  std::string nan_stl = stlb;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan_stl.data() + 84 + 12, &nan, 4);
  std::string one_more = stlb;  // announces a triangle more than it holds
  const std::uint32_t count = std::uint32_t(mesh.triangle_count()) + 1;
  std::memcpy(one_more.data() + 80, &count, 4);
  std::string far_index = plyb;
  const std::int32_t past_end = 1 << 30;
  std::memcpy(far_index.data() + far_index.size() - 4, &past_end, 4);

  return {
      // Truncated files of each format.
      {"off truncated", add_model("off", truncated(off, 0.6)), 400, "mesh_truncated"},
      {"ply ascii truncated", add_model("ply", truncated(ply, 0.6)), 400, "mesh_truncated"},
      {"ply binary truncated", add_model("ply", truncated(plyb, 0.6)), 400, "mesh_truncated"},
      {"ply binary header cut", add_model("ply", truncated(plyb, 0.02)), 400, "mesh_truncated"},
      {"stl ascii truncated", add_model("stl", truncated(stl, 0.6)), 400, "mesh_truncated"},
      {"stl binary truncated", add_model("stl", truncated(stlb, 0.6)), 400, "mesh_truncated"},
      // Garbled files.
      {"off garbled number", add_model("off", garbled(off, "\n", "\n1.2.3 x 0\n", 20)), 400,
       "mesh_parse_error"},
      {"obj garbled vertex", add_model("obj", garbled(obj, "v ", "v abc ")), 400,
       "mesh_parse_error"},
      {"ply ascii garbled face", add_model("ply", garbled(ply, "\n3 ", "\n3 x")), 400,
       "mesh_parse_error"},
      {"ply binary garbled header",
       add_model("ply", garbled(plyb, "element vertex 530", "element vertex 5x0")), 400,
       "mesh_parse_error"},
      {"ply binary index past the end", add_model("ply", far_index), 400,
       "mesh_index_out_of_range"},
      {"stl ascii garbled vertex", add_model("stl", garbled(stl, "vertex ", "vertex q")), 400,
       "mesh_parse_error"},
      {"stl binary count past the size", add_model("stl", one_more), 400, "mesh_truncated"},
      // Binary junk, named as each format and not named at all.
      {"junk as off", add_model("off", junk), 400, "mesh_parse_error"},
      {"junk as obj: no vertex lines", add_model("obj", junk), 400, "mesh_empty"},
      {"junk as ply", add_model("ply", junk), 400, "mesh_parse_error"},
      {"junk as stl: its count is past the cap", add_model("stl", junk), 422,
       "mesh_too_many_vertices"},
      {"junk unnamed", post("/v1/collections/zoo/models?id=new", junk), 415, "mesh_format_unknown"},
      // Headers announcing far more than is there.
      {"off announcing 10 million vertices", add_model("off", "OFF\n10000000 20000000 0\n"), 422,
       "mesh_too_many_vertices"},
      {"ply announcing 10 million vertices",
       add_model("ply", ply_header_only("binary_little_endian", 10'000'000, 20'000'000)), 422,
       "mesh_too_many_vertices"},
      {"stl announcing 10 million triangles", add_model("stl", stl_header_only(10'000'000)), 422,
       "mesh_too_many_vertices"},
      {"off announcing a million vertices, no data", add_model("off", "OFF\n1000000 2000000 0\n"),
       400, "mesh_truncated"},
      {"ply announcing a million vertices, no data",
       add_model("ply", ply_header_only("ascii", 1'000'000, 2'000'000)), 400, "mesh_truncated"},
      {"stl announcing 500000 triangles, no data", add_model("stl", stl_header_only(500'000)), 400,
       "mesh_truncated"},
      // Meshes that parse and cannot be indexed.
      {"off nan coordinate", add_model("off", nan_off), 400, "mesh_coordinates_not_finite"},
      {"stl nan coordinate", add_model("stl", nan_stl), 400, "mesh_coordinates_not_finite"},
      {"off infinite coordinate", add_model("off", with_line(off, 3, "0 -inf 0")), 400,
       "mesh_coordinates_not_finite"},
      {"non-manifold edge", add_model("off", reebdex::off_text(with_fin())), 422,
       "mesh_not_manifold"},
      {"open mesh: a disk", add_model("obj", obj_text(reebdex::shapes::flat_disk(6, 6, 1))), 422,
       "mesh_open"},
      {"negative face index", add_model("off", garbled(off, "\n3 ", "\n3 -1 ")), 400,
       "mesh_index_out_of_range"},
      // Bodies: none, empty, too large however sent, badly encoded.
      {"empty body", post("/v1/collections/zoo/models?id=new", ""), 400, "mesh_missing"},
      {"empty body named off", add_model("off", ""), 400, "mesh_empty"},
      {"no length",
       {"POST", "/v1/collections/zoo/models?id=new", {}, "", false},
       400,
       "mesh_missing"},
      {"content-length 2 GB, nothing sent",
       post("/v1/collections/zoo/models?id=new&format=off", "OFF\n",
            {{"Content-Length", "2147483648"}}),
       413, "body_too_large"},
      {"content-length not a number",
       post("/v1/signatures?format=off", "OFF\n", {{"Content-Length", "12abc"}}), 400,
       "bad_request"},
      {"gzip bomb: 1 GiB of zeros in 1 MiB",
       post("/v1/collections/zoo/models?id=new&format=off", gzip_bomb(1024),
            {{"Content-Encoding", "gzip"}}),
       413, "body_too_large"},
      {"gzip that is not gzip",
       post("/v1/collections/zoo/models?id=new&format=off", off, {{"Content-Encoding", "gzip"}}),
       400, "bad_request"},
      {"unknown content-encoding",
       post("/v1/collections/zoo/models?id=new&format=off", off, {{"Content-Encoding", "zstd"}}),
       415, "unsupported_media_type"},
      {"malformed chunks",
       post("/v1/signatures?format=off", "zz\r\nOFF\r\n0\r\n\r\n",
            {{"Transfer-Encoding", "chunked"}}),
       400, "bad_request"},
      {"multipart without a mesh part",
       post("/v1/collections/zoo/models",
            "--b\r\nContent-Disposition: form-data; name=\"id\"\r\n\r\nx\r\n--b--\r\n",
            {{"Content-Type", "multipart/form-data; boundary=b"}}),
       400, "mesh_missing"},
      // The wrong format.
      // Text that does not start with "solid" is binary STL, whose count (bytes 80..83, here
      // text) is checked against the cap first, as every format's header count is.
      {"obj named stl", add_model("stl", obj), 422, "mesh_too_many_vertices"},
      {"off named ply", add_model("ply", off), 400, "mesh_parse_error"},
      {"unknown format name", add_model("xyz", off), 415, "mesh_format_unknown"},
      {"png content type",
       post("/v1/collections/zoo/models?id=new", junk, {{"Content-Type", "image/png"}}), 415,
       "mesh_format_unknown"},
      // JSON bodies.
      {"oversized json", create_collection({{"name", std::string(2 * kMaxBody, 'a')}}), 413,
       "body_too_large"},
      {"json nested 100000 deep",
       post("/v1/collections", nested_json(100000), {{"Content-Type", "application/json"}}), 400,
       "invalid_json"},  // refused for its depth before it is parsed (api/json_body.h)
      {"json not an object", create_collection(json::array({"zoo"})), 400, "invalid_json"},
      {"json truncated", post("/v1/collections", R"({"name": "ab)"), 400, "invalid_json"},
      {"json name not a string", create_collection({{"name", 12}}), 400, "invalid_name"},
      {"json name empty", create_collection({{"name", ""}}), 400, "invalid_name"},
      {"collection name too long", create_collection({{"name", std::string(129, 'c')}}), 400,
       "invalid_name"},
      {"collection name with a control character", create_collection({{"name", "a\nb"}}), 400,
       "invalid_name"},
      {"collection name with a slash", create_collection({{"name", "a/b"}}), 400, "invalid_name"},
      {"collection name ..", create_collection({{"name", ".."}}), 400, "invalid_name"},
      {"collection name exists", create_collection({{"name", "zoo"}}), 409, "collection_exists"},
      // Ids and labels.
      {"id with a slash", post("/v1/collections/zoo/models?id=a/b&format=off", off), 400,
       "invalid_id"},
      {"id with an encoded slash in the path", put("/v1/collections/zoo/models/a%2Fb", off), 400,
       "invalid_path"},
      {"id ..", post("/v1/collections/zoo/models?id=..&format=off", off), 400, "invalid_id"},
      {"id .", put("/v1/collections/zoo/models/%2E?format=off", off), 400, "invalid_id"},
      {"id of invalid utf-8", put("/v1/collections/zoo/models/%FF%FE?format=off", off), 400,
       "invalid_id"},
      // An encoded NUL anywhere in a path is refused with the request head (issue 10, item 7).
      {"id with a NUL", put("/v1/collections/zoo/models/a%00b?format=off", off), 400,
       "invalid_path"},
      {"id too long",
       put("/v1/collections/zoo/models/" + std::string(129, 'i') + "?format=off", off), 400,
       "invalid_id"},
      {"label too long",
       post("/v1/collections/zoo/models?id=new&format=off&label=" + std::string(129, 'l'), off),
       400, "invalid_name"},
      {"label with a control character",
       post("/v1/collections/zoo/models?id=new&format=off&label=a%07b", off), 400, "invalid_name"},
      {"model exists", post("/v1/collections/zoo/models?id=cat0&format=off", off), 409,
       "model_exists"},
      // Parameters, routes, methods.
      {"k not a number", post("/v1/collections/zoo/search?k=1e3&format=off", off), 400,
       "invalid_parameter"},
      {"k too large", post("/v1/collections/zoo/search?k=1001&format=off", off), 400,
       "invalid_parameter"},
      {"negative offset",
       {"GET", "/v1/collections/zoo/models?offset=-1", {}, ""},
       400,
       "invalid_parameter"},
      {"limit of 2^64",
       {"GET", "/v1/collections/zoo/models?limit=18446744073709551616", {}, ""},
       400,
       "invalid_parameter"},
      {"unknown collection", post("/v1/collections/nope/models?id=x&format=off", off), 404,
       "collection_not_found"},
      {"unknown model",
       {"DELETE", "/v1/collections/zoo/models/nope", {}, ""},
       404,
       "model_not_found"},
      {"unknown route", {"GET", "/v1/zoo", {}, ""}, 404, "not_found"},
      {"wrong method", {"PUT", "/v1/collections/zoo", {}, ""}, 405, "method_not_allowed"},
      {"target too long",
       {"GET", "/v1/collections/" + std::string(20000, 'z'), {}, ""},
       414,
       "uri_too_long"},
      {"not http", {"\x01\x02", "\x03", {}, ""}, 400, "bad_request"},
  };
}

// What the daemon must accept, and the one model (in "zoo") or collection it must add.
struct Accepted {
  std::string name;
  Request request;
  std::string collection;  // the collection that appears or changes
  std::string model_id;    // the model that appears in it, or empty for a new collection
  std::string label;       // the model's label, read back verbatim
  std::string repair;      // a repair that must be reported, or empty
};

std::vector<Accepted> accepted_cases() {
  using namespace reebdex::testing;
  const TriangleMesh mesh = capsule();
  const std::string off = reebdex::off_text(mesh);
  const std::string sql_id = "x'); DROP TABLE models; --";
  const std::string sql_label = "' OR '1'='1";
  const std::string unicode_id = "猫 \xC3\xBC \xF0\x9F\x90\x88";  // 猫 ü 🐈
  auto add_as = [](const std::string& format, const std::string& bytes) {
    return post("/v1/collections/zoo/models?id=new&format=" + format, bytes);
  };
  return {
      {"off", add_as("off", off), "zoo", "new", "", ""},
      {"obj", add_as("obj", obj_text(mesh)), "zoo", "new", "", ""},
      {"ply ascii", add_as("ply", ply_ascii(mesh)), "zoo", "new", "", ""},
      {"ply binary", add_as("ply", ply_binary(mesh)), "zoo", "new", "", ""},
      {"stl ascii", add_as("stl", stl_ascii(mesh)), "zoo", "new", "", ""},
      {"stl binary", add_as("stl", stl_binary(mesh)), "zoo", "new", "", ""},
      {"stl binary, format sniffed", post("/v1/collections/zoo/models?id=new", stl_binary(mesh)),
       "zoo", "new", "", ""},
      {"gzip-compressed off",
       post("/v1/collections/zoo/models?id=new&format=off", gzip(off),
            {{"Content-Encoding", "gzip"}}),
       "zoo", "new", "", ""},
      // OBJ announces no counts: a file cut between lines, or in the last line's last index, is
      // a smaller mesh, and cleaning caps the hole this leaves.
      {"obj cut in its last index", add_as("obj", truncated(obj_text(mesh), 0.999)), "zoo", "new",
       "", "filled_holes"},
      {"obj missing a fifth of its faces", add_as("obj", truncated(obj_text(mesh), 0.8)), "zoo",
       "new", "", "filled_holes"},
      // Bytes after the last triangle of a binary STL are ignored, as other readers do.
      {"stl binary with trailing bytes", add_as("stl", stl_binary(mesh) + "extra"), "zoo", "new",
       "", ""},
      {"half a capsule: its opening is small enough to cap",
       add_as("off", reebdex::off_text(cut_in_half())), "zoo", "new", "", "filled_holes"},
      {"duplicate faces", add_as("off", reebdex::off_text(with_duplicate_faces())), "zoo", "new",
       "", "dropped_duplicate_faces"},
      {"two components", add_as("off", reebdex::off_text(two_components())), "zoo", "new", "",
       "dropped_components"},
      {"a small hole", add_as("off", reebdex::off_text(with_small_hole())), "zoo", "new", "",
       "filled_holes"},
      {"sql in id and label",
       post("/v1/collections/zoo/models?format=off&id=" + reebdex::percent_encode_segment(sql_id) +
                "&label=" + reebdex::percent_encode_segment(sql_label),
            off),
       "zoo", sql_id, sql_label, ""},
      {"unicode id and label",
       put("/v1/collections/zoo/models/" + reebdex::percent_encode_segment(unicode_id) +
               "?format=off&label=" + reebdex::percent_encode_segment("чёрный кот"),
           off),
       "zoo", unicode_id, "чёрный кот", ""},
      {"backslash in id", post("/v1/collections/zoo/models?format=off&id=a%5Cb%5C..", off), "zoo",
       "a\\b\\..", "", ""},
      {"sql in a collection name", create_collection({{"name", "z\"; DELETE FROM collections;--"}}),
       "z\"; DELETE FROM collections;--", "", "", ""},
      {"unicode collection name", create_collection({{"name", "動物園"}}), "動物園", "", "", ""},
  };
}

// ---- the daemon ----

class BadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(::testing::TempDir()) / ("reebdex-bad-input-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "admin.key") << kAdminKey << "\n";
    std::ofstream(dir_ / "search.key") << kSearchKey << "\n";
    // Strict repair: the refusals of what cleaning cannot mend are among the codes checked (the
    // default, auto, wraps those meshes instead).
    daemon_ =
        new Daemon({"--db", (dir_ / "index.sqlite3").string(), "--listen", "127.0.0.1:0",
                    "--max-body", "1m", "--admin-key-file", (dir_ / "admin.key").string(),
                    "--search-key-file", (dir_ / "search.key").string(), "--repair", "strict"},
                   (dir_ / "daemon.log").string());
    ASSERT_GT(daemon_->port(), 0) << daemon_->log();
    // A collection of three TOSCA meshes, and a second one with one.
    httplib::Client c = client();
    for (const char* name : {"zoo", "other"})
      ASSERT_EQ(c.Post("/v1/collections", auth(), json{{"name", name}}.dump(), "application/json")
                    ->status,
                201);
    for (const auto& [collection, id, label] :
         std::vector<std::tuple<std::string, std::string, std::string>>{{"zoo", "cat0", "cat"},
                                                                        {"zoo", "horse0", "horse"},
                                                                        {"zoo", "david0", "human"},
                                                                        {"other", "dog0", "dog"}}) {
      const std::string bytes = read_file(kMeshes + id + ".off");
      ASSERT_FALSE(bytes.empty()) << kMeshes << id;
      auto r = c.Post(
          "/v1/collections/" + collection + "/models?format=off&id=" + id + "&label=" + label,
          auth(), bytes, "application/octet-stream");
      ASSERT_TRUE(r);
      ASSERT_EQ(r->status, 201) << r->body;
    }
  }

  static void TearDownTestSuite() {
    delete daemon_;
    daemon_ = nullptr;
    fs::remove_all(dir_);
  }

  static httplib::Client client() {
    httplib::Client c("127.0.0.1", daemon_->port());
    c.set_read_timeout(60, 0);
    return c;
  }
  static httplib::Headers auth() { return {{"Authorization", "Bearer " + kAdminKey}}; }

  static json fingerprint() {
    httplib::Client c = client();
    return reebdex::testing::index_fingerprint(c, auth());
  }

  static bool healthy() {
    auto r = client().Get("/health");
    return r && r->status == 200 && r->body == R"({"status":"ok"})";
  }

  static fs::path dir_;
  static Daemon* daemon_;
};

fs::path BadInput::dir_;
Daemon* BadInput::daemon_ = nullptr;

TEST_F(BadInput, EveryRefusalHasItsStatusAndCodeAndChangesNothing) {
  const json before = fingerprint();
  ASSERT_TRUE(before.is_object()) << before;
  for (const Case& c : refused_cases()) {
    SCOPED_TRACE(c.name);
    const RawResponse r = raw_exchange(daemon_->port(), wire(c.request));
    EXPECT_EQ(r.status, c.status) << r.head << "\n" << r.body.substr(0, 300);
    EXPECT_EQ(error_code(r.body), c.code);
    ASSERT_TRUE(healthy()) << daemon_->log();
    EXPECT_EQ(fingerprint(), before);
    if (r.status / 100 == 2) client().Delete("/v1/collections/zoo/models/new", auth());
  }
  EXPECT_EQ(daemon_->log().find("internal error"), std::string::npos) << daemon_->log();
}

TEST_F(BadInput, AcceptedOddInputAddsOnlyItsModelOrCollection) {
  httplib::Client client = BadInput::client();
  const json before = fingerprint();
  ASSERT_TRUE(before.is_object()) << before;
  for (const Accepted& c : accepted_cases()) {
    SCOPED_TRACE(c.name);
    const RawResponse r = raw_exchange(daemon_->port(), wire(c.request));
    ASSERT_EQ(r.status, 201) << r.body.substr(0, 300);
    const json answer = json::parse(r.body, nullptr, false);
    ASSERT_TRUE(healthy()) << daemon_->log();
    json after = fingerprint();
    ASSERT_TRUE(after.is_object()) << after;
    json& collections = after["collections"];
    ASSERT_TRUE(collections.contains(c.collection)) << after;
    const std::string base = "/v1/collections/" + reebdex::percent_encode_segment(c.collection);
    if (c.model_id.empty()) {
      EXPECT_EQ(answer["name"], c.collection);
      EXPECT_EQ(collections[c.collection]["models"], json::object());
      collections.erase(c.collection);
    } else {
      EXPECT_EQ(answer["id"], c.model_id);
      EXPECT_EQ(answer["label"], c.label);
      if (!c.repair.empty()) {
        std::set<std::string> repairs;
        for (const json& repair : answer["repairs"]) repairs.insert(repair["kind"]);
        EXPECT_TRUE(repairs.count(c.repair)) << answer["repairs"];
      }
      // Read back verbatim, listed and by its own URL.
      json& models = collections[c.collection]["models"];
      ASSERT_TRUE(models.contains(c.model_id)) << models;
      EXPECT_EQ(models[c.model_id]["label"], c.label);
      const std::string url = base + "/models/" + reebdex::percent_encode_segment(c.model_id);
      auto model = client.Get(url, auth());
      ASSERT_TRUE(model);
      ASSERT_EQ(model->status, 200) << model->body;
      EXPECT_EQ(json::parse(model->body)["id"], c.model_id);
      models.erase(c.model_id);
    }
    EXPECT_EQ(after, before);
    // Undone, the index reads as before again.
    auto removed = client.Delete(
        c.model_id.empty() ? base : base + "/models/" + reebdex::percent_encode_segment(c.model_id),
        auth());
    ASSERT_TRUE(removed);
    EXPECT_EQ(removed->status, 204);
    EXPECT_EQ(fingerprint(), before);
  }
}

}  // namespace
