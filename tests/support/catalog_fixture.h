// A test fixture with a real index file in the test's temporary folder and a Catalog on it,
// reopened at will (as a restarted daemon would open it).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "catalog/catalog.h"

namespace reebdex::testing {

class CatalogFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = ::testing::TempDir() + "reebdex_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db";
    remove_files();
    open();
  }
  void TearDown() override {
    catalog_.reset();
    index_.reset();
    remove_files();
  }
  void remove_files() {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }
  // Closes and opens the index again, with a Catalog analysing through `analyser` (default: at
  // once).
  void open(MeshAnalyser analyser = {}) {
    catalog_.reset();
    index_.reset();
    auto index = ModelIndex::open(path_);
    ASSERT_TRUE(index) << index.error().message;
    index_ = std::move(*index);
    catalog_ = std::make_unique<Catalog>(*index_, CatalogOptions{}, std::move(analyser));
  }

  std::string path_;
  std::unique_ptr<ModelIndex> index_;
  std::unique_ptr<Catalog> catalog_;
};

}  // namespace reebdex::testing
