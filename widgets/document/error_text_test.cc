#include "widgets/document/error_text.h"

#include <QCoreApplication>
#include <QSet>
#include <QTranslator>
#include <gtest/gtest.h>

#include <iterator>

namespace swarmtrack {
namespace {

const ErrorCode kAllCodes[] = {
    ErrorCode::kInvalidArgument, ErrorCode::kFileNotFound,       ErrorCode::kParse,
    ErrorCode::kValidation,      ErrorCode::kUnsupportedVersion, ErrorCode::kIo,
    ErrorCode::kCancelled,       ErrorCode::kInternal,
};

TEST(ErrorTextTest, EveryCodeHasItsOwnSentence) {
  QSet<QString> sentences;
  for (ErrorCode code : kAllCodes) {
    const QString sentence = ErrorSummary(code);
    EXPECT_TRUE(sentence.endsWith('.')) << sentence.toStdString();
    sentences.insert(sentence);
  }
  EXPECT_EQ(sentences.size(), static_cast<int>(std::size(kAllCodes)));
  EXPECT_EQ(ErrorSummary(ErrorCode::kParse), "The file is not in the expected format.");
}

TEST(ErrorTextTest, LocationNamesFileLineAndField) {
  EXPECT_EQ(ErrorLocationText({"data/rig.yml", 12, "cameras[0].K"}),
            "data/rig.yml, line 12, field \u201ccameras[0].K\u201d");
  EXPECT_EQ(ErrorLocationText({"tracks.csv", 3, ""}), "tracks.csv, line 3");
  EXPECT_EQ(ErrorLocationText({"rig.json", 0, "units"}), "rig.json, field \u201cunits\u201d");
  EXPECT_EQ(ErrorLocationText({}), "");
}

TEST(ErrorTextTest, FallbackFileOnlyWhenTheLocationHasNone) {
  EXPECT_EQ(ErrorLocationText({"", 7, "x"}, "left.csv"), "left.csv, line 7, field \u201cx\u201d");
  EXPECT_EQ(ErrorLocationText({"right.csv", 7, ""}, "left.csv"), "right.csv, line 7");
}

TEST(ErrorTextTest, DialogTextHasSummaryLocationAndCoreDetail) {
  const Error error(ErrorCode::kParse, "expected a number, got 'abc'",
                    ErrorLocation{"tracks.csv", 5, "x"});
  EXPECT_EQ(ErrorText(error),
            "The file is not in the expected format.\n"
            "Location: tracks.csv, line 5, field \u201cx\u201d\n"
            "Details: expected a number, got 'abc'");
  const Error bare(ErrorCode::kCancelled, "");
  EXPECT_EQ(ErrorText(bare), "The operation was cancelled.");
}

// A catalogue loaded at run time replaces the sentence: the text really goes
// through the translator, under the context the catalogues use.
TEST(ErrorTextTest, UsesTheInstalledTranslator) {
  class UpperCaseTranslator : public QTranslator {
   public:
    bool isEmpty() const override { return false; }
    QString translate(const char* context, const char* source, const char*, int) const override {
      if (QByteArray(context) != "swarmtrack::ErrorText") return {};
      return QString::fromUtf8(source).toUpper();
    }
  };
  UpperCaseTranslator translator;
  QCoreApplication::installTranslator(&translator);
  const QString text = ErrorText(Error(ErrorCode::kIo, "disk full", ErrorLocation{"a.csv", 2, ""}));
  QCoreApplication::removeTranslator(&translator);
  EXPECT_EQ(text,
            "READING OR WRITING THE FILE FAILED.\nLOCATION: a.csv, LINE 2\nDETAILS: disk full");
}

TEST(ErrorTextTest, AnyExceptionGivesText) {
  const Error core(ErrorCode::kFileNotFound, "cannot open the file", ErrorLocation{"a.yml", 0, ""});
  const std::exception& as_std = core;
  EXPECT_EQ(ErrorText(as_std), ErrorText(core));
  EXPECT_EQ(ErrorText(std::runtime_error("out of memory")), "out of memory");
}

TEST(ErrorTextTest, StagesOfCoreHaveNames) {
  EXPECT_EQ(StageText("detect"), "detection");
  EXPECT_EQ(StageText("render"), "rendering");
  EXPECT_EQ(StageText("some-new-stage"), "some-new-stage");
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
