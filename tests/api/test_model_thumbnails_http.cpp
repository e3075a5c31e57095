// GET .../models/{id}/thumbnail.png against the real daemon: a stored model's thumbnail is a
// 128 x 128 PNG with the shape drawn in it (read back with libpng), made at indexing (the index
// file holds it before any GET), replaced with the model, gone with it; an older model without
// one answers thumbnail_missing until a reindex makes it; the key is needed as for the model.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/command_run.h"
#include "support/http_api_fixture.h"
#include "support/png_decoding.h"
#include "support/raw_sql.h"

namespace {

using namespace reebdex::testing;

double opaque_fraction(const std::vector<std::uint8_t>& rgba) {
  std::size_t opaque = 0;
  for (std::size_t i = 3; i < rgba.size(); i += 4) opaque += rgba[i] == 255;
  return rgba.empty() ? 0 : double(opaque) / double(rgba.size() / 4);
}

class ModelThumbnails : public HttpApi {};

TEST_F(ModelThumbnails, MadeAtIndexingServedAsPngReplacedAndDeletedWithTheModel) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "t");
  add(*c, "t", "cat0", "cat");
  add(*c, "t", "horse0", "horse");

  auto r = c->Get("/v1/collections/t/models/cat0/thumbnail.png", bearer(kSearchKey));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
  int width = 0, height = 0;
  const auto cat = decoded_png(r->body, &width, &height);
  ASSERT_FALSE(cat.empty());
  EXPECT_EQ(width, 128);
  EXPECT_EQ(height, 128);
  EXPECT_GT(opaque_fraction(cat), 0.05);  // the shape is drawn
  EXPECT_EQ(cat[3], 0);                   // the corner is background

  // Replacing the model replaces its picture: a horse is not the cat's.
  auto put = c->Put("/v1/collections/t/models/cat0?format=off", bearer(kAdminKey), mesh("horse0"),
                    "application/octet-stream");
  ASSERT_TRUE(put && put->status == 200) << (put ? put->body : "no answer");
  auto replaced = c->Get("/v1/collections/t/models/cat0/thumbnail.png", bearer(kSearchKey));
  auto horse = c->Get("/v1/collections/t/models/horse0/thumbnail.png", bearer(kSearchKey));
  ASSERT_TRUE(replaced && horse);
  EXPECT_NE(replaced->body, r->body);
  EXPECT_EQ(replaced->body, horse->body);

  auto no_key = c->Get("/v1/collections/t/models/horse0/thumbnail.png");
  ASSERT_TRUE(no_key);
  EXPECT_EQ(no_key->status, 401);
  auto unknown = c->Get("/v1/collections/t/models/nope/thumbnail.png", bearer(kSearchKey));
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(error_code(unknown), "model_not_found");

  auto deleted = c->Delete("/v1/collections/t/models/horse0", bearer(kAdminKey));
  ASSERT_TRUE(deleted && deleted->status == 204);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  // Stored with the model (one row each left, the deleted model's gone by the cascade).
  EXPECT_EQ(sql_number(db(), "SELECT count(*) FROM thumbnails"), 1);
}

TEST_F(ModelThumbnails, AnOlderModelWithoutOneSaysSoUntilAReindexMakesIt) {
  {
    auto daemon = start();
    auto c = client(*daemon);
    create_collection(*c, "t");
    add(*c, "t", "cat0", "cat");
    EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  }
  // As a model stored before schema 6 is: no thumbnail row.
  sql_number(db(), "DELETE FROM thumbnails");
  {
    auto daemon = start();
    auto c = client(*daemon);
    auto r = c->Get("/v1/collections/t/models/cat0/thumbnail.png", bearer(kSearchKey));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 404);
    EXPECT_EQ(error_code(r), "thumbnail_missing");
    EXPECT_NE(r->body.find("reindex"), std::string::npos) << r->body;
    EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  }
  const CommandRun reindex = run_reebdex_with_stderr("reindex --db " + db() + " --collection t");
  ASSERT_EQ(reindex.exit_code, 0) << reindex.out << reindex.err;
  auto daemon = start();
  auto c = client(*daemon);
  auto r = c->Get("/v1/collections/t/models/cat0/thumbnail.png", bearer(kSearchKey));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

}  // namespace
