#pragma once

#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"

namespace swarmtrack {

// Streaming RFC 4180 reader with a header row. Every accessor that fails
// throws Error(kParse) naming the file, the line and the column, so readers
// built on it give users precise messages for free.
//
//   CsvReader csv(path);                 // reads the header
//   const int x = csv.RequireColumn("x");
//   while (csv.Next()) double v = csv.GetDouble(x);
class CsvReader {
 public:
  // Opens a file; throws kFileNotFound when it cannot be read, and kParse
  // when the header row is missing.
  explicit CsvReader(const std::string& path);
  // Reads from a stream; source_name is used in messages.
  CsvReader(std::unique_ptr<std::istream> stream, std::string source_name);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }

  // Index of a header column, or -1.
  int FindColumn(std::string_view name) const;
  // Index of a header column; throws when it is missing.
  int RequireColumn(std::string_view name) const;

  // Advances to the next non-empty record. Returns false at the end.
  bool Next();
  // 1-based line number where the current record starts.
  int line() const { return record_line_; }
  int field_count() const { return static_cast<int>(fields_.size()); }

  // Field accessors for the current record. Missing trailing fields read as
  // empty. The number accessors reject empty, partial and non-finite text.
  std::string_view GetString(int column) const;
  bool IsEmpty(int column) const;
  double GetDouble(int column) const;
  std::optional<double> GetOptionalDouble(int column) const;
  int64_t GetInt(int column) const;
  std::optional<int64_t> GetOptionalInt(int column) const;

  // Throws Error(kParse) located at the current record and column.
  [[noreturn]] void Fail(int column, const std::string& message) const;
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  bool ReadRecord(std::vector<std::string>* fields);
  std::string ColumnName(int column) const;

  std::unique_ptr<std::istream> stream_;
  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
  int next_line_ = 1;
  int record_line_ = 0;
};

// Parses a whole field as a number; returns false on any leftover text.
bool ParseDouble(std::string_view text, double* value);
bool ParseInt(std::string_view text, int64_t* value);

// Shortest text that reads back to exactly the same double.
std::string FormatDouble(double value);

// Writes RFC 4180 records, quoting fields that need it.
class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}
  CsvWriter& Field(std::string_view text);
  CsvWriter& Field(double value);
  CsvWriter& Field(int64_t value);
  CsvWriter& Field(int value) { return Field(static_cast<int64_t>(value)); }
  CsvWriter& EmptyField() { return Field(std::string_view()); }
  void EndRow();

 private:
  void Separator();
  std::ostream& out_;
  bool row_started_ = false;
};

}  // namespace swarmtrack
