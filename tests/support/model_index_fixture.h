// The fixture of the ModelIndex tests (storage/test_model_index*): a fresh index file per test
// (removed with its -wal, -shm and -journal at the end) and samples analysed once per suite, six
// generated shapes and four TOSCA characters, each as uploaded (OFF bytes) and as analysed.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/model_index.h"
#include "support/shapes.h"

namespace reebdex::testing {

inline const std::string kTosca = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";

// A mesh as uploaded and its analysis.
struct Sample {
  std::string id, label, bytes;
  MeshFormat format = MeshFormat::off;
  MeshAnalysis analysis;
};

inline Sample generated(const std::string& id, const std::string& label, const TriangleMesh& mesh) {
  Sample s{id, label, off_text(mesh), MeshFormat::off, {}};
  Result<MeshAnalysis> a = analyse_mesh_bytes(s.bytes, s.format);
  EXPECT_TRUE(a) << id << ": " << a.error().message;
  if (a) s.analysis = std::move(*a);
  return s;
}

inline Sample tosca(const std::string& file, const std::string& label) {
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
    for (const char* suffix :
         {"", "-wal", "-shm", "-journal", ".reebdex-charts", ".reebdex-charts.writing"})
      std::filesystem::remove(p + suffix);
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
  static inline std::vector<Sample>* samples_ = nullptr;
};

}  // namespace reebdex::testing
