#include "core/calibration/storage_tree.h"

#include "core/base/error.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <chrono>
#include <cmath>
#include <string>

namespace swarmtrack {
namespace {

using namespace std::string_literals;

Error ExpectParseError(const std::string& text, const std::string& path = "test.yml") {
  try {
    ParseStorageText(text, path);
  } catch (const Error& e) {
    EXPECT_EQ(e.location().file, path);
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return Error(ErrorCode::kInternal, "no error");
}

// What cv::FileStorage writes in each of its formats, for one document.
std::string WrittenByOpenCv(int format) {
  cv::FileStorage fs("x", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | format);
  fs << "version" << 1 << "units"
     << "mm"
     << "name"
     << "my camera";
  fs << "K" << (cv::Mat_<double>(3, 3) << 1600, 0, 399.5, 0, 1600.25, 300, 0, 0, 1);
  fs << "f" << (cv::Mat_<float>(1, 2) << 1.5f, -2.0f);
  fs << "one" << (cv::Mat_<double>(1, 1) << 7.0);
  fs << "imageSize" << cv::Size(640, 480);
  fs << "cameras"
     << "["
     << "{"
     << "name"
     << "left"
     << "image_width" << 800 << "}"
     << "{"
     << "name"
     << "right"
     << "}"
     << "]";
  fs << "tiny" << -2.5e-10;
  return fs.releaseAndGetString();
}

class EveryOpenCvFormat : public ::testing::TestWithParam<int> {};

TEST_P(EveryOpenCvFormat, ReadsWhatCvFileStorageWrites) {
  const StorageNode root = ParseStorageText(WrittenByOpenCv(GetParam()), "written");
  ASSERT_TRUE(root.IsMap());
  EXPECT_EQ(root.keys(), (std::vector<std::string>{"version", "units", "name", "K", "f", "one",
                                                   "imageSize", "cameras", "tiny"}));
  EXPECT_TRUE(root["version"].IsInt());
  EXPECT_EQ(root["version"].AsInt(), 1);
  EXPECT_EQ(root["units"].AsString(), "mm");
  EXPECT_EQ(root["name"].AsString(), "my camera");
  const StorageNode& K = root["K"];
  ASSERT_TRUE(K.IsMap());
  EXPECT_EQ(K.tag(), "opencv-matrix");
  EXPECT_EQ(K["rows"].AsInt(), 3);
  EXPECT_EQ(K["cols"].AsInt(), 3);
  EXPECT_EQ(K["dt"].AsString(), "d");
  ASSERT_EQ(K["data"].size(), 9u);
  EXPECT_DOUBLE_EQ(K["data"][2].AsReal(), 399.5);
  EXPECT_DOUBLE_EQ(K["data"][4].AsReal(), 1600.25);
  EXPECT_DOUBLE_EQ(K["data"][8].AsReal(), 1.0);
  EXPECT_EQ(root["f"]["dt"].AsString(), "f");
  EXPECT_DOUBLE_EQ(root["f"]["data"][1].AsReal(), -2.0);
  // XML writes a one-element list as a bare number.
  const StorageNode& one = root["one"]["data"];
  EXPECT_DOUBLE_EQ(one.IsSeq() ? one[0].AsReal() : one.AsReal(), 7.0);
  ASSERT_TRUE(root["imageSize"].IsSeq());
  EXPECT_EQ(root["imageSize"][0].AsInt(), 640);
  EXPECT_EQ(root["imageSize"][1].AsInt(), 480);
  const StorageNode& cameras = root["cameras"];
  ASSERT_TRUE(cameras.IsSeq());
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0]["name"].AsString(), "left");
  EXPECT_EQ(cameras[0]["image_width"].AsInt(), 800);
  EXPECT_EQ(cameras[1]["name"].AsString(), "right");
  EXPECT_TRUE(cameras[2].IsNone());
  EXPECT_TRUE(cameras[1]["image_width"].IsNone());
  EXPECT_DOUBLE_EQ(root["tiny"].AsReal(), -2.5e-10);
  EXPECT_TRUE(root["absent"].IsNone());
}

INSTANTIATE_TEST_SUITE_P(Formats, EveryOpenCvFormat,
                         ::testing::Values(cv::FileStorage::FORMAT_YAML,
                                           cv::FileStorage::FORMAT_XML,
                                           cv::FileStorage::FORMAT_JSON));

TEST(StorageTree, YamlLinesAreOneBased) {
  const StorageNode root = ParseStorageText("%YAML:1.0\n---\na: 1\nb:\n  - x\n", "t.yml");
  EXPECT_EQ(root["a"].line(), 3);
  EXPECT_EQ(root["b"][0].line(), 5);
}

TEST(StorageTree, NonFiniteNumbersAreNumbers) {
  const StorageNode root = ParseStorageText("%YAML:1.0\na: [ .Inf, -.Inf, .Nan, inf ]\n", "t.yml");
  EXPECT_TRUE(std::isinf(root["a"][0].AsReal()));
  EXPECT_LT(root["a"][1].AsReal(), 0.0);
  EXPECT_TRUE(std::isnan(root["a"][2].AsReal()));
  EXPECT_TRUE(root["a"][3].IsString());
}

TEST(StorageTree, QuotedNumbersAreStrings) {
  const StorageNode root = ParseStorageText("%YAML:1.0\na: \"12\"\nb: 12\n", "t.yml");
  EXPECT_TRUE(root["a"].IsString());
  EXPECT_TRUE(root["b"].IsInt());
}

// The file from issue 23: cv::FileStorage 4.6 parses it forever.
TEST(StorageTree, RefusesTheFileThatHungOpenCv) {
  const std::string hang = "%YAML:1.0\n-----1.0\n.0\n--M";
  ASSERT_EQ(hang.size(), 25u);
  for (const char* path : {"hang.yml", "hang.xml"}) {
    const auto start = std::chrono::steady_clock::now();
    const Error e = ExpectParseError(hang, path);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_NE(e.message().find("expected a map of keys at the top level"), std::string::npos)
        << e.what();
  }
}

TEST(StorageTree, BrokenInputGetsLocatedMessages) {
  struct Case {
    std::string text;
    std::string message;
    int line;  // 0 = not checked
  };
  const Case cases[] = {
      {"", "the file is empty", 0},
      {"  \n\n", "only blank space", 0},
      {"version: 1\n", "YAML must start with \"%YAML:1.0\"", 0},
      {"%YAML:1.0\na: 1\nb\0: 2\n"s, "binary data (a NUL byte)", 3},
      {"%YAML:1.0\na: [1, 2\n", "syntax error", 0},
      {"%YAML:1.0\na: 1\na: 2\n", "the key \"a\" appears twice", 3},
      {"%YAML:1.0\n- 1\n- 2\n", "found a list", 2},
      {"%YAML:1.0\n\"\": 1\n", "a key is empty", 2},
      {"%YAML:1.0\n? [a, b]\n: 1\n", "a key must be a plain name", 0},
      {"%YAML:1.0\na: &x [1, 2]\nb: [*x, *x]\n", "", 0},  // small aliases are fine
      {"<?xml version=\"1.0\"?>\n<opencv_storage>\n<a>1</b>\n</opencv_storage>\n",
       "syntax error", 3},
      {"<?xml version=\"1.0\"?>\n<root><a>1</a></root>\n", "expected the root element", 2},
      {"<?xml version=\"1.0\"?>\n<opencv_storage>\n<a>1<b>2</b></a>\n</opencv_storage>\n",
       "mixes text and elements", 3},
      {"<?xml version=\"1.0\"?>\n<opencv_storage>\n<a><_>1</_><b>2</b></a>\n</opencv_storage>\n",
       "mixes list items", 3},
      {"<?xml version=\"1.0\"?>\n<opencv_storage><a>\"open</a></opencv_storage>\n",
       "is not closed", 0},
      {"{\n  \"a\": 1,\n  \"b\": [1, .Inf]\n}\n", "syntax error", 3},
      // Found by rig_fuzzer: nlohmann-json throws out_of_range, not parse_error, here.
      {"{\n  \"a\": 8.1379768134937380e89221941\n}\n", "number overflow", 0},
      {"{\n  \"a\": 1,\n  \"a\": 2\n}\n", "", 0},  // nlohmann keeps one value
      {"[1, 2]\n", "YAML must start with", 0},
  };
  for (const Case& bad : cases) {
    SCOPED_TRACE(bad.text);
    if (bad.message.empty()) {
      EXPECT_NO_THROW(ParseStorageText(bad.text, "t"));
      continue;
    }
    const Error e = ExpectParseError(bad.text, "t");
    EXPECT_NE(e.message().find(bad.message), std::string::npos) << e.what();
    if (bad.line > 0) {
      EXPECT_EQ(e.location().line, bad.line) << e.what();
    }
  }
}

TEST(StorageTree, DeepNestingIsRefusedInWords) {
  for (const std::string& open : {std::string("["), std::string("- ")}) {
    std::string yaml = "%YAML:1.0\na: ";
    if (open == "- ") yaml += "\n";
    for (int i = 0; i < 100; ++i) yaml += open;
    yaml += "1";
    if (open == "[") yaml += std::string(100, ']');
    const Error e = ExpectParseError(yaml + "\n");
    EXPECT_NE(e.message().find("nesting deeper than"), std::string::npos) << e.what();
  }
  std::string json = "{\"a\": ";
  for (int i = 0; i < 100; ++i) json += "[";
  json += std::string(100, ']') + "}";
  EXPECT_NE(ExpectParseError(json).message().find("nesting deeper than"), std::string::npos);
  std::string xml = "<?xml version=\"1.0\"?>\n<opencv_storage>";
  for (int i = 0; i < 100; ++i) xml += "<_>";
  for (int i = 0; i < 100; ++i) xml += "</_>";
  xml += "</opencv_storage>\n";
  EXPECT_NE(ExpectParseError(xml).message().find("nesting deeper than"), std::string::npos);
}

// "Billion laughs": each alias doubles the document; expanding it would take
// 2^30 nodes.
TEST(StorageTree, AliasBombsAreRefused) {
  std::string yaml = "%YAML:1.0\na0: &a0 [1, 1]\n";
  for (int i = 1; i <= 30; ++i) {
    yaml += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) +
            ", *a" + std::to_string(i - 1) + "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const Error e = ExpectParseError(yaml);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_NE(e.message().find("aliases"), std::string::npos) << e.what();
}

TEST(StorageTree, MissingFilesAndDirectories) {
  try {
    ReadStorageFile(::testing::TempDir() + "/no_such_rig.yml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFileNotFound);
  }
  try {
    ReadStorageFile(::testing::TempDir());
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("is a directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmtrack
