#include "core/io/csv.h"

#include <sstream>

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

CsvReader ReaderFor(const std::string& text) {
  return CsvReader(std::make_unique<std::istringstream>(text), "test.csv");
}

TEST(CsvReader, ReadsHeaderAndTypedFields) {
  CsvReader csv = ReaderFor("frame,x,label\n0,1.5,a\n2,-3e-2,\n");
  const int frame = csv.RequireColumn("frame");
  const int x = csv.RequireColumn("x");
  const int label = csv.RequireColumn("label");
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.line(), 2);
  EXPECT_EQ(csv.GetInt(frame), 0);
  EXPECT_DOUBLE_EQ(csv.GetDouble(x), 1.5);
  EXPECT_EQ(csv.GetString(label), "a");
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.line(), 3);
  EXPECT_DOUBLE_EQ(csv.GetDouble(x), -0.03);
  EXPECT_TRUE(csv.IsEmpty(label));
  EXPECT_FALSE(csv.Next());
}

TEST(CsvReader, HandlesQuotesCrlfAndBlankLines) {
  CsvReader csv = ReaderFor("id,label\r\n1,\"a, \"\"b\"\"\"\r\n\r\n2,\"two\nlines\"\n3,x");
  const int label = csv.RequireColumn("label");
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.GetString(label), "a, \"b\"");
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.line(), 4);
  EXPECT_EQ(csv.GetString(label), "two\nlines");
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.line(), 6);
  EXPECT_EQ(csv.GetString(label), "x");
  EXPECT_FALSE(csv.Next());
}

TEST(CsvReader, BadNumberNamesFileLineAndColumn) {
  CsvReader csv = ReaderFor("frame,x\n0,1\n1,abc\n");
  const int x = csv.RequireColumn("x");
  ASSERT_TRUE(csv.Next());
  ASSERT_TRUE(csv.Next());
  try {
    csv.GetDouble(x);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_EQ(e.location().line, 3);
    EXPECT_EQ(e.location().key, "x");
    EXPECT_NE(std::string(e.what()).find("test.csv:3: x: expected a finite number"),
              std::string::npos)
        << e.what();
  }
}

TEST(CsvReader, RejectsNonFiniteAndPartialNumbers) {
  for (const char* bad : {"nan", "inf", "1.5x", "1 2", "--1", "0x10"}) {
    double v;
    EXPECT_FALSE(ParseDouble(bad, &v)) << bad;
  }
  int64_t i;
  EXPECT_FALSE(ParseInt("1.5", &i));
  EXPECT_TRUE(ParseInt(" 42 ", &i));
  EXPECT_EQ(i, 42);
}

TEST(CsvReader, MissingColumnAndTooManyFieldsAreErrors) {
  CsvReader csv = ReaderFor("frame,x\n0,1,2\n");
  EXPECT_THROW(csv.RequireColumn("y"), Error);
  EXPECT_EQ(csv.FindColumn("y"), -1);
  EXPECT_THROW(csv.Next(), Error);
}

TEST(CsvReader, EmptyInputAndUnclosedQuote) {
  EXPECT_THROW(ReaderFor(""), Error);
  CsvReader csv = ReaderFor("a\n\"open\n");
  EXPECT_THROW(csv.Next(), Error);
}

TEST(CsvReader, MissingFileIsFileNotFound) {
  try {
    CsvReader csv("/nonexistent/dir/file.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFileNotFound);
    EXPECT_EQ(e.location().file, "/nonexistent/dir/file.csv");
  }
}

TEST(CsvWriter, RoundTripsQuotedTextAndExactDoubles) {
  std::ostringstream out;
  CsvWriter writer(out);
  writer.Field("label").Field("value").EndRow();
  const double value = 0.1 + 0.2;
  writer.Field("a,\"b\"").Field(value).EndRow();
  CsvReader csv = ReaderFor(out.str());
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.GetString(0), "a,\"b\"");
  EXPECT_EQ(csv.GetDouble(1), value);
  EXPECT_EQ(FormatDouble(0.5), "0.5");
}

}  // namespace
}  // namespace swarmtrack
