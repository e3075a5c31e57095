// Labels files read as RFC 4180 CSV (server/labels_csv.h, server/csv_text.h), from real files:
// quoting, line ends, the byte order mark, the header rule, every refusal naming its line; the
// datasets' files; eval's --matrix read back by the same rules; a folder given as --labels.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "server/csv_text.h"
#include "server/labels_csv.h"
#include "support/command_run.h"

namespace {

namespace fs = std::filesystem;
using reebdex::read_labels_csv;
using Labels = std::map<std::string, std::string>;

const std::string kDatasets = std::string(REEBDEX_SHARED_DIR) + "/datasets";

class LabelsCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("labels-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A labels file holding exactly `bytes` (binary: line ends as written).
  std::string file_of(const std::string& bytes) {
    const std::string path = (dir_ / ("labels" + std::to_string(++files_) + ".csv")).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  Labels read(const std::string& bytes) {
    auto labels = read_labels_csv(file_of(bytes));
    EXPECT_TRUE(labels.ok()) << labels.error().message;
    return labels ? *labels : Labels{};
  }

  // `bytes` are refused with labels_malformed, a message "PATH:LINE: ..." that holds `words`.
  void expect_refused(const std::string& bytes, int line, const std::string& words) {
    const std::string path = file_of(bytes);
    auto labels = read_labels_csv(path);
    ASSERT_FALSE(labels.ok()) << "accepted: " << bytes;
    EXPECT_EQ(labels.error().code, "labels_malformed");
    const std::string& message = labels.error().message;
    EXPECT_EQ(message.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
  }

  fs::path dir_;
  int files_ = 0;
};

TEST_F(LabelsCsv, QuotedFieldWithACommaAndDoubledQuotes) {
  EXPECT_EQ(read("file,class\n\"a,b.off\",cat\nc.off,\"say \"\"hi\"\"\"\n"),
            (Labels{{"a,b.off", "cat"}, {"c.off", "say \"hi\""}}));
}

TEST_F(LabelsCsv, CrLfAndLoneCrLineEnds) {
  const Labels expected{{"a.off", "cat"}, {"b.off", "dog"}};
  EXPECT_EQ(read("file,class\r\na.off,cat\r\nb.off,dog\r\n"), expected);
  EXPECT_EQ(read("file,class\ra.off,cat\rb.off,dog"), expected);
  // Lines are counted the same with either: the error is on line 3.
  expect_refused("file,class\r\na.off,cat\r\na.off,dog\r\n", 3, "listed again");
  expect_refused("file,class\ra.off,cat\ra.off,dog\r", 3, "(first on line 2)");
}

TEST_F(LabelsCsv, ByteOrderMarkAtTheStart) {
  const std::string byte_order_mark = "\xEF\xBB\xBF";
  EXPECT_EQ(read(byte_order_mark + "file,class\na.off,cat\n"), (Labels{{"a.off", "cat"}}));
}

TEST_F(LabelsCsv, LineEndInsideQuotesAndBlankLines) {
  const std::string path = file_of("file,class\na.off,\"two\nlines\"\n\nb.off,cat\nb.off,dog\n");
  auto labels = read_labels_csv(path);
  ASSERT_FALSE(labels.ok());
  // a.off's row takes lines 2 and 3, line 4 is blank: b.off is on lines 5 and 6.
  EXPECT_EQ(labels.error().message, path + ":6: b.off is listed again (first on line 5)");
  EXPECT_EQ(read("file,class\na.off,\"two\r\nlines\"\n\n\nb.off,cat\n"),
            (Labels{{"a.off", "two\r\nlines"}, {"b.off", "cat"}}));
}

TEST_F(LabelsCsv, AcceptedHeaders) {
  for (const char* header : {"file,class", "file,label", "File,Class", "FILE,LABEL"})
    EXPECT_EQ(read(std::string(header) + "\na.off,cat\n"), (Labels{{"a.off", "cat"}})) << header;
  EXPECT_EQ(read("\"file\",\"class\"\n"), Labels{});  // a header alone: no labels
}

TEST_F(LabelsCsv, MissingHeaderIsAnErrorOnLineOne) {
  const std::string missing = "cat0.off,cat\ncat1.off,cat\n";
  expect_refused(missing, 1, "the header is missing");
  expect_refused(missing, 1, "(cat0.off,cat)");
}

TEST_F(LabelsCsv, WrongHeaders) {
  expect_refused("name,kind\na.off,cat\n", 1, "the header (name,kind) is not file,class");
  expect_refused("file,class,extra\na.off,cat\n", 1, "is not file,class");
  expect_refused(" file,class\na.off,cat\n", 1, "is not file,class");
  expect_refused("", 1, "the file is empty");
}

TEST_F(LabelsCsv, RowsOfOtherThanTwoFields) {
  expect_refused("file,class\na.off,cat\nb.off,cat,x\n", 3, "3 fields, expected 2");
  expect_refused("file,class\nb.off\n", 2, "1 field, expected 2");
  expect_refused("file,class\nb.off,cat,\n", 2, "3 fields");
}

TEST_F(LabelsCsv, DuplicateFile) {
  expect_refused("file,class\na.off,cat\nb.off,cat\na.off,dog\n", 4,
                 "a.off is listed again (first on line 2)");
}

TEST_F(LabelsCsv, BlanksAroundAFileNameOrALabel) {
  expect_refused("file,class\na.off, cat\n", 2, "the label \" cat\" of a.off has blanks");
  expect_refused("file,class\na.off,\"cat\t\"\n", 2, "has blanks");
  expect_refused("file,class\nb.off,cat\na.off ,cat\n", 3, "the file name \"a.off \"");
  EXPECT_EQ(read("file,class\na.off,big cat\n"), (Labels{{"a.off", "big cat"}}));  // inside: kept
}

TEST_F(LabelsCsv, EmptyFileNameOrLabel) {
  expect_refused("file,class\na.off,\n", 2, "the label of a.off is empty");
  expect_refused("file,class\na.off,\"\"\n", 2, "is empty");
  expect_refused("file,class\n,cat\n", 2, "the file name is empty");
}

TEST_F(LabelsCsv, QuotesOutOfPlace) {
  expect_refused("file,class\na.off,cat\nb.off,\"cat\n", 3, "a quoted field is not closed");
  expect_refused("file,class\na.off,ca\"t\n", 2, "a quote inside a field");
  expect_refused("file,class\na.off,\"cat\"s\n", 2, "text after a field's closing quote");
}

TEST_F(LabelsCsv, AFolderOrAMissingFileIsRefused) {
  auto folder = read_labels_csv(dir_.string());
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().code, "labels_unreadable");
  EXPECT_EQ(folder.error().message,
            dir_.string() + " is a folder: --labels takes a labels file (CSV, file,class)");
  auto missing = read_labels_csv((dir_ / "none.csv").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, "labels_unreadable");
  EXPECT_NE(missing.error().message.find("No such file or directory"), std::string::npos);
  // Both commands that take --labels say so and stop (index before it opens the index).
  for (const std::string& command :
       {"index --db " + (dir_ / "x.db").string() + " --collection c --labels " + dir_.string() +
            " " + dir_.string(),
        "eval " + dir_.string() + " --labels " + dir_.string()}) {
    const auto r = reebdex::testing::run_reebdex_with_stderr(command);
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_NE(r.err.find(dir_.string() + " is a folder: --labels takes a labels file"),
              std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.db"));
}

TEST_F(LabelsCsv, TheDatasetsFilesRead) {
  for (const char* name : {"tosca5k/labels.csv", "tosca5k/labels-kind.csv"}) {
    auto labels = read_labels_csv(kDatasets + "/" + name);
    ASSERT_TRUE(labels.ok()) << labels.error().message;
    EXPECT_EQ(labels->size(), 100u) << name;
    EXPECT_EQ(labels->count("cat0.off"), 1u);
  }
  EXPECT_EQ(read_labels_csv(kDatasets + "/tosca5k/labels.csv")->at("david0.off"), "david");
  EXPECT_EQ(read_labels_csv(kDatasets + "/tosca5k/labels-kind.csv")->at("david0.off"), "human");
  auto realworld = read_labels_csv(kDatasets + "/realworld/labels.csv");
  ASSERT_TRUE(realworld.ok()) << realworld.error().message;
  EXPECT_EQ(realworld->size(), 273u);
}

TEST(CsvField, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(reebdex::csv_field("cat0.off"), "cat0.off");
  EXPECT_EQ(reebdex::csv_field(" a b "), " a b ");
  EXPECT_EQ(reebdex::csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(reebdex::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(reebdex::csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(reebdex::csv_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(reebdex::csv_field(""), "");
}

// eval --matrix writes file names and labels with commas and quotes so that the labels reader's
// CSV rules read them back: every row has the header's field count and the names as they were.
TEST_F(LabelsCsv, EvalMatrixReadsBackByTheSameRules) {
  const std::string meshes = kDatasets + "/tosca5k/meshes";
  const std::string odd_file = "cat,\"0\".off", odd_label = "cat, \"felis\"";
  fs::copy_file(meshes + "/cat0.off", dir_ / odd_file);
  for (const char* name : {"cat1.off", "horse0.off", "horse5.off"})
    fs::copy_file(meshes + "/" + name, dir_ / name);
  const std::string labels = file_of(
      "file,class\n\"cat,\"\"0\"\".off\",\"cat, \"\"felis\"\"\"\ncat1.off,\"cat, \"\"felis\"\"\"\n"
      "horse0.off,horse\nhorse5.off,horse\n");
  ASSERT_EQ(read_labels_csv(labels)->at(odd_file), odd_label);
  const std::string matrix = (dir_ / "matrix.csv").string();
  const auto r = reebdex::testing::run_reebdex("eval " + dir_.string() + " --labels " + labels +
                                               " --method d2 --matrix " + matrix);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::stringstream text;
  text << std::ifstream(matrix, std::ios::binary).rdbuf();
  auto rows = reebdex::parse_csv_rows(text.str(), matrix);
  ASSERT_TRUE(rows.ok()) << rows.error().message;
  ASSERT_EQ(rows->size(), 5u);
  for (const auto& row : *rows) EXPECT_EQ(row.fields.size(), 6u) << row.line;
  const auto& header = (*rows)[0].fields;
  EXPECT_EQ(header[0], "file");
  EXPECT_EQ(header[1], "label");
  EXPECT_EQ(header[2], odd_file);  // the models by file name: ',' sorts before '1'
  EXPECT_EQ(header[3], "cat1.off");
  EXPECT_EQ((*rows)[1].fields[0], odd_file);
  EXPECT_EQ((*rows)[1].fields[1], odd_label);
  EXPECT_EQ((*rows)[1].fields[2], "0");  // its distance to itself
  EXPECT_EQ((*rows)[2].fields[1], odd_label);
  EXPECT_EQ((*rows)[3].fields[1], "horse");
  // And the matrix's first two columns are a labels file: its header is an accepted one.
  EXPECT_TRUE(reebdex::is_labels_header(header[0], header[1]));
}

}  // namespace
