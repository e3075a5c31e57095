// ModelIndex on real SQLite files with real analyses (generated shapes and TOSCA meshes):
// collections and models are created, listed, paged, replaced and deleted (cascading to their
// rows); everything survives a reopen with identical signatures; stored meshes come back byte
// for byte; awkward ids go through bound parameters; damaged chart rows, future schemas and a
// second connection are refused; a failed write leaves rows and snapshot as they were; readers
// never see a torn snapshot while a writer writes; a loaded collection ranks exactly like the
// freshly computed charts; and write_copy gives a consistent copy. Row counts are checked with
// raw sqlite3 on the closed file (the index holds the file's lock while open).
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "core/matching/ranking.h"
#include "core/mesh/mesh_writing.h"
#include "storage/model_index.h"
#include "storage/schema_migrations.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;

const std::string kTosca = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";

// A mesh as uploaded and its analysis.
struct Sample {
  std::string id, label, bytes;
  MeshFormat format = MeshFormat::off;
  MeshAnalysis analysis;
};

Sample generated(const std::string& id, const std::string& label, const TriangleMesh& mesh) {
  Sample s{id, label, off_text(mesh), MeshFormat::off, {}};
  Result<MeshAnalysis> a = analyse_mesh_bytes(s.bytes, s.format);
  EXPECT_TRUE(a) << id << ": " << a.error().message;
  if (a) s.analysis = std::move(*a);
  return s;
}

Sample tosca(const std::string& file, const std::string& label) {
  std::ifstream in(kTosca + "/" + file, std::ios::binary);
  EXPECT_TRUE(in) << kTosca << "/" << file;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  Sample s{file.substr(0, file.find('.')), label, bytes.str(), MeshFormat::off, {}};
  Result<MeshAnalysis> a = analyse_mesh_bytes(s.bytes, s.format);
  EXPECT_TRUE(a) << file << ": " << a.error().message;
  if (a) s.analysis = std::move(*a);
  return s;
}

// Raw SQL on a closed index file, independent of the code under test.
std::int64_t sql_number(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr), SQLITE_OK)
      << sql << ": " << sqlite3_errmsg(db);
  std::int64_t value = -1;
  if (sqlite3_step(statement) == SQLITE_ROW) value = sqlite3_column_int64(statement, 0);
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return value;
}

void sql_run(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  char* message = nullptr;
  const int code = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  EXPECT_EQ(code, SQLITE_OK) << sql << ": " << (message ? message : "");
  sqlite3_free(message);
  sqlite3_close(db);
}

bool same_chart(const ChartDescriptor& a, const ChartDescriptor& b) {
  return a.chart_id == b.chart_id && a.area_ratio == b.area_ratio &&
         a.f_span_ratio == b.f_span_ratio &&
         std::memcmp(a.signature.data(), b.signature.data(), sizeof(Signature)) == 0 &&
         std::memcmp(a.log_signature.data(), b.log_signature.data(), sizeof(Signature)) == 0;
}

bool same_set(const ChartSet& a, const ChartSet& b) {
  if (a.minimum_disks != b.minimum_disks || a.disks.size() != b.disks.size() ||
      a.annuli.size() != b.annuli.size())
    return false;
  for (std::size_t i = 0; i < a.disks.size(); ++i)
    if (!same_chart(a.disks[i], b.disks[i])) return false;
  for (std::size_t i = 0; i < a.annuli.size(); ++i)
    if (!same_chart(a.annuli[i], b.annuli[i])) return false;
  return true;
}

void expect_same_snapshot(const IndexSnapshot& a, const IndexSnapshot& b) {
  ASSERT_EQ(a.collections.size(), b.collections.size());
  for (std::size_t c = 0; c < a.collections.size(); ++c) {
    const CollectionSnapshot& x = *a.collections[c];
    const CollectionSnapshot& y = *b.collections[c];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.ids, y.ids);
    EXPECT_EQ(x.labels, y.labels);
    ASSERT_EQ(x.charts.size(), y.charts.size());
    for (std::size_t m = 0; m < x.charts.size(); ++m)
      EXPECT_TRUE(same_set(x.charts[m], y.charts[m])) << x.name << "/" << x.ids[m];
  }
}

class ModelIndexTest : public ::testing::Test {
 protected:
  // Analysed once for the whole suite: six generated shapes and four TOSCA characters.
  static void SetUpTestSuite() {
    samples_ = new std::vector<Sample>();
    for (int limbs : {0, 2, 3, 5})
      samples_->push_back(
          generated("limbs" + std::to_string(limbs), "limbs", shapes::body_with_limbs(limbs, 12)));
    samples_->push_back(generated("sphere", "round", shapes::icosphere(4)));
    samples_->push_back(generated("genus2", "holes", shapes::genus_surface(2, 8)));
    for (const auto& [file, label] : {std::pair<std::string, std::string>{"cat0.off", "cat"},
                                      {"dog0.off", "dog"},
                                      {"horse0.off", "horse"},
                                      {"david0.off", "david"}})
      samples_->push_back(tosca(file, label));
  }
  static void TearDownTestSuite() {
    delete samples_;
    samples_ = nullptr;
  }

  void SetUp() override {
    path_ = file_for("main");
    remove_files(path_);
  }
  void TearDown() override {
    for (const std::string& p : made_) remove_files(p);
  }

  std::string file_for(const std::string& tag) {
    const std::string p = ::testing::TempDir() + "reebdex_index_" + std::to_string(getpid()) + "_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                          tag + ".db";
    made_.push_back(p);
    return p;
  }
  static void remove_files(const std::string& p) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(p + suffix);
  }

  std::unique_ptr<ModelIndex> open_index() { return open_index(path_); }
  static std::unique_ptr<ModelIndex> open_index(const std::string& p) {
    auto index = ModelIndex::open(p);
    EXPECT_TRUE(index) << index.error().code << ": " << index.error().message;
    return index ? std::move(*index) : nullptr;
  }

  static const std::vector<Sample>& samples() { return *samples_; }
  static const Sample& sample(const std::string& id) {
    for (const Sample& s : *samples_)
      if (s.id == id) return s;
    ADD_FAILURE() << "no sample " << id;
    return samples_->front();
  }
  static ModelToStore to_store(const Sample& s) {
    return {s.id, s.label, s.bytes, s.format, &s.analysis};
  }
  static ModelToStore to_store(const Sample& s, const std::string& id, const std::string& label) {
    return {id, label, s.bytes, s.format, &s.analysis};
  }
  // Puts every sample into `collection` (created first).
  static void put_all(ModelIndex& index, const std::string& collection) {
    ASSERT_TRUE(index.create_collection(collection));
    for (const Sample& s : samples()) {
      auto put = index.put_model(collection, to_store(s), false);
      ASSERT_TRUE(put) << s.id << ": " << put.error().message;
    }
  }
  static std::int64_t total_charts() {
    std::int64_t n = 0;
    for (const Sample& s : samples()) n += std::int64_t(s.analysis.signature.charts.size());
    return n;
  }

  std::string path_;
  std::vector<std::string> made_;
  static std::vector<Sample>* samples_;
};

std::vector<Sample>* ModelIndexTest::samples_ = nullptr;

// --- collections -------------------------------------------------------------------------------

TEST_F(ModelIndexTest, CreatesListsAndDeletesCollections) {
  auto index = open_index();
  ASSERT_TRUE(index);
  ASSERT_TRUE(index->create_collection("zebra"));
  Result<CollectionInfo> made = index->create_collection("apes");
  ASSERT_TRUE(made) << made.error().message;
  EXPECT_EQ(made->name, "apes");
  EXPECT_EQ(made->models, 0);

  Result<std::vector<CollectionInfo>> all = index->collections();
  ASSERT_TRUE(all);
  ASSERT_EQ(all->size(), 2u);
  EXPECT_EQ((*all)[0].name, "apes");  // by name
  EXPECT_EQ((*all)[1].name, "zebra");
  EXPECT_EQ((*all)[0].created_at, made->created_at);

  EXPECT_EQ(index->create_collection("apes").error().code, "collection_exists");
  ASSERT_EQ(index->snapshot()->collections.size(), 2u);
  EXPECT_NE(index->snapshot()->find("zebra"), nullptr);

  ASSERT_TRUE(index->delete_collection("apes"));
  EXPECT_EQ(index->collection("apes").error().code, "collection_not_found");
  EXPECT_EQ(index->delete_collection("apes").error().code, "collection_not_found");
  EXPECT_EQ(index->snapshot()->find("apes"), nullptr);
  ASSERT_TRUE(index->collection("zebra"));
}

TEST_F(ModelIndexTest, CreatedAtIsUtcIso8601FromTheClock) {
  auto index = open_index();
  const std::time_t before = std::time(nullptr);
  Result<CollectionInfo> made = index->create_collection("c");
  const std::time_t after = std::time(nullptr);
  ASSERT_TRUE(made);
  ASSERT_TRUE(std::regex_match(made->created_at, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << made->created_at;
  std::tm utc{};
  ASSERT_NE(strptime(made->created_at.c_str(), "%Y-%m-%dT%H:%M:%SZ", &utc), nullptr);
  const std::time_t stamped = timegm(&utc);
  EXPECT_GE(stamped, before);
  EXPECT_LE(stamped, after);
  auto put = index->put_model("c", to_store(sample("sphere")), false);
  ASSERT_TRUE(put);
  EXPECT_GE(put->created_at, made->created_at);  // ISO 8601 sorts as text
}

TEST_F(ModelIndexTest, DeletingACollectionCascadesToItsModelsAndCharts) {
  {
    auto index = open_index();
    put_all(*index, "doomed");
    ASSERT_TRUE(index->create_collection("kept"));
    ASSERT_TRUE(index->put_model("kept", to_store(sample("cat0")), false));
  }
  const std::int64_t cat_charts = std::int64_t(sample("cat0").analysis.signature.charts.size());
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), std::int64_t(samples().size()) + 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), total_charts() + cat_charts);
  {
    auto index = open_index();
    ASSERT_TRUE(index->delete_collection("doomed"));
    EXPECT_EQ(index->snapshot()->collections.size(), 1u);
  }
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM collections"), 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), cat_charts);
}

// --- models ------------------------------------------------------------------------------------

TEST_F(ModelIndexTest, SummaryDescribesTheAnalysis) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  const Sample& s = sample("genus2");
  Result<ModelSummary> put = index->put_model("c", to_store(s), false);
  ASSERT_TRUE(put) << put.error().message;
  EXPECT_EQ(put->id, "genus2");
  EXPECT_EQ(put->label, "holes");
  EXPECT_EQ(put->vertices, s.analysis.clean.mesh.vertex_count());
  EXPECT_EQ(put->faces, s.analysis.clean.mesh.triangle_count());
  EXPECT_EQ(put->genus, 2);
  EXPECT_EQ(put->charts, int(s.analysis.signature.charts.size()));
  EXPECT_DOUBLE_EQ(put->surface_area, s.analysis.signature.surface_area);
  EXPECT_EQ(put->content_hash, sha256_hex(s.bytes));
  EXPECT_EQ(put->signature_version, kSignatureVersion);
  Result<ModelSummary> read = index->model("c", "genus2");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->id, put->id);
  EXPECT_EQ(read->vertices, put->vertices);
  EXPECT_EQ(read->faces, put->faces);
  EXPECT_EQ(read->genus, put->genus);
  EXPECT_EQ(read->charts, put->charts);
  EXPECT_EQ(read->surface_area, put->surface_area);
  EXPECT_EQ(read->content_hash, put->content_hash);
  EXPECT_EQ(read->created_at, put->created_at);
  EXPECT_EQ(index->collection("c")->models, 1);
}

TEST_F(ModelIndexTest, ListsModelsInIdOrderPaged) {
  auto index = open_index();
  put_all(*index, "c");
  std::vector<std::string> ids;
  for (const Sample& s : samples()) ids.push_back(s.id);
  std::sort(ids.begin(), ids.end());

  std::int64_t total = -1;
  Result<std::vector<ModelSummary>> all = index->models("c", 0, 100, &total);
  ASSERT_TRUE(all) << all.error().message;
  EXPECT_EQ(total, std::int64_t(ids.size()));
  ASSERT_EQ(all->size(), ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ((*all)[i].id, ids[i]);
  EXPECT_EQ(index->snapshot()->find("c")->ids, ids);  // the snapshot's order too

  std::vector<std::string> paged;
  for (std::int64_t offset = 0; offset < total; offset += 3) {
    Result<std::vector<ModelSummary>> page = index->models("c", offset, 3, &total);
    ASSERT_TRUE(page);
    EXPECT_LE(page->size(), 3u);
    for (const ModelSummary& m : *page) paged.push_back(m.id);
  }
  EXPECT_EQ(paged, ids);
  EXPECT_TRUE(index->models("c", total, 10, nullptr)->empty());
  EXPECT_TRUE(index->models("c", 0, 0, nullptr)->empty());
  EXPECT_TRUE(index->models("c", 0, -1, nullptr)->empty());  // never "no limit"
  EXPECT_EQ(index->models("c", -5, 2, nullptr)->front().id, ids[0]);
  EXPECT_EQ(index->models("missing", 0, 10, &total).error().code, "collection_not_found");
  const ModelSummary& cat =
      *std::find_if(all->begin(), all->end(), [](const ModelSummary& m) { return m.id == "cat0"; });
  EXPECT_EQ(cat.charts, int(sample("cat0").analysis.signature.charts.size()));
}

TEST_F(ModelIndexTest, DeletesModels) {
  auto index = open_index();
  put_all(*index, "c");
  ASSERT_TRUE(index->delete_model("c", "dog0"));
  EXPECT_EQ(index->model("c", "dog0").error().code, "model_not_found");
  EXPECT_EQ(index->delete_model("c", "dog0").error().code, "model_not_found");
  EXPECT_EQ(index->delete_model("nowhere", "dog0").error().code, "collection_not_found");
  const auto c = index->snapshot()->find("c");
  EXPECT_EQ(c->ids.size(), samples().size() - 1);
  EXPECT_EQ(std::find(c->ids.begin(), c->ids.end(), "dog0"), c->ids.end());
  EXPECT_EQ(index->collection("c")->models, std::int64_t(samples().size()) - 1);
  index.reset();
  const std::int64_t dog_charts = std::int64_t(sample("dog0").analysis.signature.charts.size());
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), total_charts() - dog_charts);
}

TEST_F(ModelIndexTest, ExistingModelIsKeptUnlessReplaced) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  Result<ModelSummary> first = index->put_model("c", to_store(sample("cat0"), "m", "first"), false);
  ASSERT_TRUE(first);
  const auto before = index->snapshot();

  Result<ModelSummary> again =
      index->put_model("c", to_store(sample("dog0"), "m", "second"), false);
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().code, "model_exists");
  EXPECT_EQ(index->snapshot(), before);  // nothing published
  EXPECT_EQ(index->model("c", "m")->label, "first");

  Result<ModelSummary> replaced =
      index->put_model("c", to_store(sample("dog0"), "m", "second"), true);
  ASSERT_TRUE(replaced) << replaced.error().message;
  EXPECT_EQ(replaced->label, "second");
  EXPECT_EQ(replaced->created_at, first->created_at);  // the model's, not the version's
  EXPECT_EQ(replaced->content_hash, sha256_hex(sample("dog0").bytes));
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->ids.size(), 1u);
  EXPECT_EQ(c->labels[0], "second");
  EXPECT_TRUE(same_set(c->charts[0], chart_set(sample("dog0").analysis.signature)));
  EXPECT_EQ(index->mesh("c", "m")->bytes, sample("dog0").bytes);
  // The old version is still what `before` shows: readers holding it are unaffected.
  EXPECT_EQ(before->find("c")->labels[0], "first");
  index.reset();
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"),
            std::int64_t(sample("dog0").analysis.signature.charts.size()));  // no leftovers
}

TEST_F(ModelIndexTest, SnapshotHoldsTheChartSetsOfTheAnalyses) {
  auto index = open_index();
  put_all(*index, "c");
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->ids.size(), samples().size());
  for (std::size_t i = 0; i < c->ids.size(); ++i) {
    const Sample& s = sample(c->ids[i]);
    EXPECT_EQ(c->labels[i], s.label);
    EXPECT_TRUE(same_set(c->charts[i], chart_set(s.analysis.signature))) << s.id;
  }
}

// --- reopening, meshes, copies ------------------------------------------------------------------

TEST_F(ModelIndexTest, ReopeningFindsEverythingAsItWas) {
  std::shared_ptr<const IndexSnapshot> before;
  std::vector<ModelSummary> summaries;
  {
    auto index = open_index();
    put_all(*index, "first");
    ASSERT_TRUE(index->create_collection("second"));
    ASSERT_TRUE(index->create_collection("empty"));
    for (const char* id : {"horse0", "limbs3"})
      ASSERT_TRUE(index->put_model("second", to_store(sample(id), id, "other"), false));
    before = index->snapshot();
    summaries = *index->models("first", 0, 1000, nullptr);
  }
  auto index = open_index();
  ASSERT_TRUE(index);
  expect_same_snapshot(*before, *index->snapshot());
  EXPECT_EQ(index->snapshot()->collections.size(), 3u);
  EXPECT_TRUE(index->snapshot()->find("empty")->ids.empty());
  Result<std::vector<ModelSummary>> after = index->models("first", 0, 1000, nullptr);
  ASSERT_TRUE(after);
  ASSERT_EQ(after->size(), summaries.size());
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    EXPECT_EQ((*after)[i].id, summaries[i].id);
    EXPECT_EQ((*after)[i].content_hash, summaries[i].content_hash);
    EXPECT_EQ((*after)[i].created_at, summaries[i].created_at);
    EXPECT_EQ((*after)[i].charts, summaries[i].charts);
  }
}

TEST_F(ModelIndexTest, StoredMeshComesBackByteIdentical) {
  auto index = open_index();
  put_all(*index, "c");
  ASSERT_TRUE(index->put_model(
      "c", {"empty-bytes", "", "", MeshFormat::stl, &sample("sphere").analysis}, false));
  index.reset();
  index = open_index();  // from the file, not from memory
  for (const Sample& s : samples()) {
    Result<StoredMesh> mesh = index->mesh("c", s.id);
    ASSERT_TRUE(mesh) << s.id << ": " << mesh.error().message;
    EXPECT_EQ(mesh->bytes, s.bytes) << s.id;
    EXPECT_EQ(mesh->format, MeshFormat::off);
    EXPECT_EQ(mesh->label, s.label);
    Result<std::optional<std::string>> hash = index->content_hash("c", s.id);
    ASSERT_TRUE(hash);
    ASSERT_TRUE(hash->has_value());
    EXPECT_EQ(**hash, sha256_hex(s.bytes));
  }
  Result<StoredMesh> empty = index->mesh("c", "empty-bytes");
  ASSERT_TRUE(empty) << empty.error().message;
  EXPECT_EQ(empty->bytes, "");
  EXPECT_EQ(empty->format, MeshFormat::stl);
  EXPECT_FALSE(index->content_hash("c", "no-such-model")->has_value());
  EXPECT_EQ(index->content_hash("no-such", "x").error().code, "collection_not_found");
  EXPECT_EQ(index->mesh("c", "no-such-model").error().code, "model_not_found");
  index.reset();
  // Compressed: the file is smaller than the meshes it holds.
  std::int64_t bytes = 0;
  for (const Sample& s : samples()) bytes += std::int64_t(s.bytes.size());
  EXPECT_LT(sql_number(path_, "SELECT SUM(length(mesh)) FROM models"), bytes / 2);
  EXPECT_EQ(sql_number(path_, "SELECT SUM(mesh_size) FROM models"), bytes);
}

TEST_F(ModelIndexTest, DamagedStoredMeshIsCorrupt) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("sphere")), false));
  }
  sql_run(path_, "UPDATE models SET mesh_size = mesh_size + 1");
  auto index = open_index();
  EXPECT_EQ(index->mesh("c", "sphere").error().code, "storage_corrupt");
}

TEST_F(ModelIndexTest, WriteCopyIsAConsistentIndexAndNeverOverwrites) {
  auto index = open_index();
  put_all(*index, "c");
  const std::string copy = file_for("copy");
  Result<bool> written = index->write_copy(copy);
  ASSERT_TRUE(written) << written.error().message;
  ASSERT_TRUE(index->delete_model("c", "cat0"));  // later writes do not reach the copy
  Result<bool> again = index->write_copy(copy);
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().code, "storage_error");
  EXPECT_NE(again.error().message.find("already exists"), std::string::npos);
  auto copied = open_index(copy);
  ASSERT_TRUE(copied);
  const auto c = copied->snapshot()->find("c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->ids.size(), samples().size());
  EXPECT_EQ(copied->mesh("c", "cat0")->bytes, sample("cat0").bytes);
}

// --- names -------------------------------------------------------------------------------------

TEST_F(ModelIndexTest, AwkwardIdsAreJustText) {
  auto index = open_index();
  const std::string collection = "it's \"a\" collection; --";
  ASSERT_TRUE(index->create_collection(collection));
  const std::vector<std::string> ids = {"a/b", "x'; DROP TABLE models; --", "日本語", "%_*?",
                                        "Robert'); DELETE FROM charts; --"};
  for (const std::string& id : ids) {
    Result<ModelSummary> put =
        index->put_model(collection, to_store(sample("sphere"), id, id), false);
    ASSERT_TRUE(put) << id << ": " << put.error().message;
  }
  for (const std::string& id : ids) {
    EXPECT_EQ(index->model(collection, id)->id, id);
    EXPECT_EQ(index->mesh(collection, id)->label, id);
  }
  EXPECT_EQ(index->collection(collection)->models, std::int64_t(ids.size()));
  // LIKE-style characters are not patterns: "%_*?" matches only itself.
  EXPECT_EQ(index->model(collection, "%").error().code, "model_not_found");
  ASSERT_TRUE(index->delete_model(collection, "a/b"));
  index.reset();
  index = open_index();
  const auto c = index->snapshot()->find(collection);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->ids.size(), ids.size() - 1);
  index.reset();
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), std::int64_t(ids.size()) - 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'"), 3);
}

TEST_F(ModelIndexTest, InvalidNamesAreRefusedEverywhere) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  const auto before = index->snapshot();
  const std::string long_name(129, 'n');
  for (const std::string& bad : {std::string(), long_name, std::string("a\nb"),
                                 std::string("\xff\xfe"), std::string("nul\0", 4)}) {
    EXPECT_EQ(index->create_collection(bad).error().code, "invalid_name");
    EXPECT_EQ(index->delete_collection(bad).error().code, "invalid_name");
    EXPECT_EQ(index->collection(bad).error().code, "invalid_name");
    EXPECT_EQ(index->put_model(bad, to_store(sample("sphere")), false).error().code,
              "invalid_name");
    EXPECT_EQ(index->put_model("c", to_store(sample("sphere"), bad, ""), false).error().code,
              "invalid_name");
    EXPECT_EQ(index->delete_model("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->model("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->mesh("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->content_hash("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->models(bad, 0, 10, nullptr).error().code, "invalid_name");
  }
  EXPECT_EQ(
      index->put_model("c", to_store(sample("sphere"), "ok", "bad\tlabel"), false).error().code,
      "invalid_name");
  EXPECT_TRUE(index->create_collection(std::string(128, 'n')));
  EXPECT_EQ(index->snapshot()->collections.size(), 2u);
  EXPECT_EQ(before->collections.size(), 1u);
}

TEST_F(ModelIndexTest, ModelWithoutAnAnalysisIsRefused) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  Result<ModelSummary> put =
      index->put_model("c", {"m", "", "bytes", MeshFormat::off, nullptr}, false);
  ASSERT_FALSE(put);
  EXPECT_EQ(put.error().code, "storage_error");
}

// --- refusals at open --------------------------------------------------------------------------

TEST_F(ModelIndexTest, NewFileGetsTheLatestSchemaVersion) {
  { ASSERT_TRUE(open_index()); }
  EXPECT_EQ(sql_number(path_, "PRAGMA user_version"), latest_schema_version());
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'"), 3);
}

TEST_F(ModelIndexTest, ShortenedChartBlobIsCorruptAtOpen) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("horse0")), false));
  }
  sql_run(path_, "UPDATE charts SET samples = substr(samples, 1, 255) WHERE chart_index = 1");
  EXPECT_EQ(sql_number(path_, "SELECT length(samples) FROM charts WHERE chart_index = 1"), 255);
  Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
  EXPECT_NE(index.error().message.find("255"), std::string::npos) << index.error().message;
}

TEST_F(ModelIndexTest, GappedChartIndicesAreCorruptAtOpen) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("limbs3")), false));
  }
  sql_run(path_, "DELETE FROM charts WHERE chart_index = 0");
  Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
}

TEST_F(ModelIndexTest, FutureSchemaVersionIsCorruptAtOpen) {
  { ASSERT_TRUE(open_index()); }
  sql_run(path_, "PRAGMA user_version = 99");
  Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
}

TEST_F(ModelIndexTest, FileThatIsNotADatabaseIsCorrupt) {
  std::ofstream(path_) << std::string(8192, 'x');
  Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
}

TEST_F(ModelIndexTest, UnopenablePathIsAStorageError) {
  Result<std::unique_ptr<ModelIndex>> index =
      ModelIndex::open(::testing::TempDir() + "no-such-directory-for-reebdex/index.db");
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_error");
  EXPECT_NE(index.error().message.find("no-such-directory"), std::string::npos);
}

TEST_F(ModelIndexTest, SecondConnectionToTheFileIsRefused) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  Result<std::unique_ptr<ModelIndex>> second = ModelIndex::open(path_);
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().code, "storage_busy");
  EXPECT_NE(second.error().message.find("in use"), std::string::npos) << second.error().message;
  // Nor can a raw connection read behind the index's back.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  EXPECT_NE(sqlite3_exec(db, "SELECT COUNT(*) FROM collections", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  EXPECT_TRUE(index->put_model("c", to_store(sample("sphere")), false));  // the first still works
}

// The lock is the file's, not the process's: a daemon elsewhere keeps a CLI run out.
TEST_F(ModelIndexTest, AnotherProcessHoldingTheFileKeepsThisOneOut) {
  { ASSERT_TRUE(open_index()); }
  int opened[2], finish[2];
  ASSERT_EQ(pipe(opened), 0);
  ASSERT_EQ(pipe(finish), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto index = ModelIndex::open(path_);
    const char ok = index ? 'y' : 'n';
    (void)!write(opened[1], &ok, 1);
    char done = 0;
    (void)!read(finish[0], &done, 1);
    _exit(0);
  }
  char ok = 0;
  ASSERT_EQ(read(opened[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  Result<std::unique_ptr<ModelIndex>> refused = ModelIndex::open(path_);
  const char done = 'd';
  (void)!write(finish[1], &done, 1);
  int status = 0;
  waitpid(child, &status, 0);
  for (int fd : {opened[0], opened[1], finish[0], finish[1]}) close(fd);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "storage_busy");
  EXPECT_NE(refused.error().message.find("in use"), std::string::npos);
  EXPECT_TRUE(open_index());  // free again once the other process has gone
}

// A write that returned is on disk: a process that dies right after it (no destructors, no
// checkpoint; the WAL is left behind) loses nothing.
TEST_F(ModelIndexTest, CommittedWritesSurviveAProcessThatDies) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto index = ModelIndex::open(path_);
    bool ok = index && (*index)->create_collection("c") &&
              (*index)->put_model("c", to_store(sample("cat0")), false);
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(fs::exists(path_ + "-wal"));
  auto index = open_index();
  ASSERT_TRUE(index);
  const auto c = index->snapshot()->find("c");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->ids.size(), 1u);
  EXPECT_TRUE(same_set(c->charts[0], chart_set(sample("cat0").analysis.signature)));
  EXPECT_EQ(index->mesh("c", "cat0")->bytes, sample("cat0").bytes);
}

// --- failed writes -----------------------------------------------------------------------------

TEST_F(ModelIndexTest, WriteToAMissingCollectionChangesNothing) {
  auto index = open_index();
  put_all(*index, "c");
  const auto before = index->snapshot();
  Result<ModelSummary> put = index->put_model("missing", to_store(sample("cat0")), false);
  ASSERT_FALSE(put);
  EXPECT_EQ(put.error().code, "collection_not_found");
  EXPECT_EQ(index->snapshot(), before);
  index.reset();
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), std::int64_t(samples().size()));
}

// A trigger makes the third chart insert fail: the model row and two charts are already
// written inside the transaction when the write fails, so only a rollback restores the file.
TEST_F(ModelIndexTest, WriteFailingHalfWayIsRolledBackWhole) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("cat0"), "kept", "old"), false));
  }
  const std::int64_t charts_before = sql_number(path_, "SELECT COUNT(*) FROM charts");
  sql_run(path_,
          "CREATE TRIGGER fail_third_chart BEFORE INSERT ON charts WHEN NEW.chart_index = 2 "
          "BEGIN SELECT RAISE(ABORT, 'simulated failure'); END");
  {
    auto index = open_index();
    const auto before = index->snapshot();
    ASSERT_GE(sample("dog0").analysis.signature.charts.size(), 3u);
    Result<ModelSummary> added = index->put_model("c", to_store(sample("dog0"), "new", "x"), false);
    ASSERT_FALSE(added);
    EXPECT_EQ(added.error().code, "storage_error");
    EXPECT_NE(added.error().message.find("simulated failure"), std::string::npos)
        << added.error().message;
    Result<ModelSummary> replaced =
        index->put_model("c", to_store(sample("dog0"), "kept", "new"), true);
    ASSERT_FALSE(replaced);
    EXPECT_EQ(index->snapshot(), before);  // nothing published
    EXPECT_EQ(index->model("c", "new").error().code, "model_not_found");
    EXPECT_EQ(index->model("c", "kept")->label, "old");
    EXPECT_EQ(index->mesh("c", "kept")->bytes, sample("cat0").bytes);
    EXPECT_EQ(index->collection("c")->models, 1);
    // The connection is usable after the rollback.
    ASSERT_TRUE(index->create_collection("after"));
  }
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), charts_before);
  sql_run(path_, "DROP TRIGGER fail_third_chart");
  auto index = open_index();
  EXPECT_TRUE(same_set(index->snapshot()->find("c")->charts[0],
                       chart_set(sample("cat0").analysis.signature)));
}

// --- concurrency -------------------------------------------------------------------------------

std::string numbered_id(const char* prefix, int i) {
  char id[32];
  std::snprintf(id, sizeof id, "%s%03d", prefix, i);
  return id;
}

// Labels say which sample a model was written from, so a reader can tell that the label and the
// charts at one position of a snapshot come from the same write.
TEST_F(ModelIndexTest, ReadersNeverSeeATornSnapshot) {
  const std::size_t n = samples().size();
  std::vector<ChartSet> expected;
  for (const Sample& s : samples()) expected.push_back(chart_set(s.analysis.signature));
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("busy"));
  ASSERT_TRUE(index->create_collection("quiet"));
  ASSERT_TRUE(index->put_model("quiet", to_store(samples()[0], "only", "0"), false));

  std::atomic<bool> done{false};
  std::atomic<int> snapshots_checked{0}, problems{0};
  auto check = [&](const IndexSnapshot& s) {
    for (const auto& c : s.collections) {
      if (c->ids.size() != c->labels.size() || c->ids.size() != c->charts.size()) return false;
      if (!std::is_sorted(c->ids.begin(), c->ids.end())) return false;
      for (std::size_t m = 0; m < c->ids.size(); ++m) {
        const std::size_t which = std::stoul(c->labels[m]);
        if (which >= n || c->charts[m].size() == 0 || !same_set(c->charts[m], expected[which]))
          return false;
      }
    }
    return s.find("quiet") && s.find("quiet")->ids.size() == 1;
  };
  auto reader = [&] {
    while (!done.load()) {
      if (!check(*index->snapshot())) ++problems;
      ++snapshots_checked;
    }
  };
  std::vector<std::thread> readers;
  for (int r = 0; r < 2; ++r) readers.emplace_back(reader);
  int writes = 0;
  auto put = [&](int i, std::size_t which, bool replace) {
    return index->put_model(
        "busy", to_store(samples()[which], numbered_id("m", i), std::to_string(which)), replace);
  };
  for (int i = 0; i < 40; ++i, ++writes) ASSERT_TRUE(put(i, std::size_t(i) % n, false));
  // Replaced by another sample, so both the label and the charts change.
  for (int i = 0; i < 20; ++i, ++writes) ASSERT_TRUE(put(i, std::size_t(i + 1) % n, true));
  for (int i = 30; i < 40; ++i, ++writes)
    ASSERT_TRUE(index->delete_model("busy", numbered_id("m", i)));
  done = true;
  for (std::thread& t : readers) t.join();
  EXPECT_EQ(problems.load(), 0);
  EXPECT_GT(snapshots_checked.load(), writes);
  EXPECT_EQ(index->snapshot()->find("busy")->ids.size(), 30u);
}

TEST_F(ModelIndexTest, ConcurrentWritersAllLand) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  std::vector<std::thread> writers;
  std::atomic<int> failures{0};
  for (int w = 0; w < 4; ++w)
    writers.emplace_back([&, w] {
      for (int i = 0; i < 5; ++i) {
        const Sample& s = samples()[std::size_t(w * 5 + i) % samples().size()];
        const std::string id = numbered_id("w", w * 100 + i);
        if (!index->put_model("c", to_store(s, id, s.label), false)) ++failures;
      }
    });
  for (std::thread& t : writers) t.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(index->snapshot()->find("c")->ids.size(), 20u);
  const auto before = index->snapshot();
  index.reset();
  index = open_index();
  expect_same_snapshot(*before, *index->snapshot());
}

// --- ranking -----------------------------------------------------------------------------------

TEST_F(ModelIndexTest, LoadedCollectionRanksLikeTheFreshCharts) {
  {
    auto index = open_index();
    put_all(*index, "c");
  }
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->ids.size(), samples().size());
  std::vector<ChartSet> fresh;
  for (const std::string& id : c->ids) fresh.push_back(chart_set(sample(id).analysis.signature));
  const int k = int(fresh.size());
  for (const Sample& query : samples()) {
    const ChartSet q = chart_set(query.analysis.signature);
    const std::vector<RankedModel> loaded = rank_models(q, c->charts, k);
    const std::vector<RankedModel> expected = rank_models(q, fresh, k);
    ASSERT_EQ(loaded.size(), expected.size());
    for (std::size_t r = 0; r < loaded.size(); ++r) {
      EXPECT_EQ(loaded[r].index, expected[r].index) << query.id << " rank " << r;
      EXPECT_EQ(loaded[r].distance, expected[r].distance) << query.id << " rank " << r;
      EXPECT_EQ(loaded[r].matches.size(), expected[r].matches.size());
    }
    EXPECT_EQ(c->ids[std::size_t(loaded[0].index)], query.id);  // itself first, at distance 0
    EXPECT_EQ(loaded[0].distance, 0.0);
  }
}

}  // namespace
}  // namespace reebdex
