#include "core/io/csv.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace swarmtrack {

CsvReader::CsvReader(const std::string& path) : source_(path) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) {
    throw Error(ErrorCode::kFileNotFound, "cannot open the file for reading", {path, 0, ""});
  }
  stream_ = std::move(file);
  if (!ReadRecord(&header_)) {
    throw Error(ErrorCode::kParse, "the file is empty; expected a header row", {path, 1, ""});
  }
  for (std::string& name : header_) {
    // Tolerate a UTF-8 byte-order mark and surrounding spaces in names.
    if (&name == &header_.front() && name.rfind("\xEF\xBB\xBF", 0) == 0) name.erase(0, 3);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\r')) name.pop_back();
    while (!name.empty() && name.front() == ' ') name.erase(0, 1);
  }
}

CsvReader::CsvReader(std::unique_ptr<std::istream> stream, std::string source_name)
    : stream_(std::move(stream)), source_(std::move(source_name)) {
  if (!ReadRecord(&header_)) {
    throw Error(ErrorCode::kParse, "the file is empty; expected a header row", {source_, 1, ""});
  }
}

int CsvReader::FindColumn(std::string_view name) const {
  for (size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int CsvReader::RequireColumn(std::string_view name) const {
  const int index = FindColumn(name);
  if (index < 0) {
    std::string names;
    for (const auto& h : header_) names += (names.empty() ? "" : ",") + h;
    throw Error(ErrorCode::kParse,
                "missing required column '" + std::string(name) + "' (header is: " + names + ")",
                {source_, 1, std::string(name)});
  }
  return index;
}

bool CsvReader::ReadRecord(std::vector<std::string>* fields) {
  fields->clear();
  std::string field;
  bool in_quotes = false;
  bool any_char = false;
  bool field_was_quoted = false;
  record_line_ = next_line_;
  std::istream& in = *stream_;
  for (int c = in.get(); c != EOF; c = in.get()) {
    any_char = true;
    if (in_quotes) {
      if (c == '"') {
        if (in.peek() == '"') {
          field.push_back('"');
          in.get();
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') ++next_line_;
        field.push_back(static_cast<char>(c));
      }
      continue;
    }
    if (c == '"' && field.empty() && !field_was_quoted) {
      in_quotes = true;
      field_was_quoted = true;
    } else if (c == ',') {
      fields->push_back(std::move(field));
      field.clear();
      field_was_quoted = false;
    } else if (c == '\r') {
      // Part of a CRLF line end, or stray; ignored outside quotes.
    } else if (c == '\n') {
      ++next_line_;
      fields->push_back(std::move(field));
      // Skip blank lines between records.
      if (fields->size() == 1 && (*fields)[0].empty() && !field_was_quoted) {
        fields->clear();
        field.clear();
        any_char = false;
        record_line_ = next_line_;
        continue;
      }
      return true;
    } else {
      field.push_back(static_cast<char>(c));
    }
  }
  if (in_quotes) {
    throw Error(ErrorCode::kParse, "a quoted field is not closed before the end of the file",
                {source_, record_line_, ""});
  }
  if (!any_char) return false;
  fields->push_back(std::move(field));
  if (fields->size() == 1 && (*fields)[0].empty() && !field_was_quoted) return false;
  return true;
}

bool CsvReader::Next() {
  if (!ReadRecord(&fields_)) return false;
  if (fields_.size() > header_.size()) {
    Fail("the row has " + std::to_string(fields_.size()) + " fields but the header has " +
         std::to_string(header_.size()));
  }
  return true;
}

std::string CsvReader::ColumnName(int column) const {
  if (column >= 0 && column < static_cast<int>(header_.size())) return header_[column];
  return "column " + std::to_string(column + 1);
}

std::string_view CsvReader::GetString(int column) const {
  if (column < 0 || column >= static_cast<int>(fields_.size())) return {};
  return fields_[column];
}

bool CsvReader::IsEmpty(int column) const {
  std::string_view text = GetString(column);
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  return text.empty();
}

double CsvReader::GetDouble(int column) const {
  if (IsEmpty(column)) Fail(column, "expected a number, found an empty field");
  double value = 0;
  if (!ParseDouble(GetString(column), &value)) {
    Fail(column, "expected a finite number, found '" + std::string(GetString(column)) + "'");
  }
  return value;
}

std::optional<double> CsvReader::GetOptionalDouble(int column) const {
  if (column < 0 || IsEmpty(column)) return std::nullopt;
  return GetDouble(column);
}

int64_t CsvReader::GetInt(int column) const {
  if (IsEmpty(column)) Fail(column, "expected an integer, found an empty field");
  int64_t value = 0;
  if (!ParseInt(GetString(column), &value)) {
    Fail(column, "expected an integer, found '" + std::string(GetString(column)) + "'");
  }
  return value;
}

std::optional<int64_t> CsvReader::GetOptionalInt(int column) const {
  if (column < 0 || IsEmpty(column)) return std::nullopt;
  return GetInt(column);
}

void CsvReader::Fail(int column, const std::string& message) const {
  throw Error(ErrorCode::kParse, message, {source_, record_line_, ColumnName(column)});
}

void CsvReader::Fail(const std::string& message) const {
  throw Error(ErrorCode::kParse, message, {source_, record_line_, ""});
}

namespace {
std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}
}  // namespace

bool ParseDouble(std::string_view text, double* value) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), *value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() &&
         std::isfinite(*value);
}

bool ParseInt(std::string_view text, int64_t* value) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), *value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

std::string FormatDouble(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void CsvWriter::Separator() {
  if (row_started_) out_.put(',');
  row_started_ = true;
}

CsvWriter& CsvWriter::Field(std::string_view text) {
  Separator();
  const bool needs_quotes = text.find_first_of(",\"\r\n") != std::string_view::npos;
  if (!needs_quotes) {
    out_ << text;
    return *this;
  }
  out_.put('"');
  for (char c : text) {
    if (c == '"') out_.put('"');
    out_.put(c);
  }
  out_.put('"');
  return *this;
}

CsvWriter& CsvWriter::Field(double value) {
  Separator();
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out_.write(buffer, result.ptr - buffer);
  return *this;
}

CsvWriter& CsvWriter::Field(int64_t value) {
  Separator();
  out_ << value;
  return *this;
}

void CsvWriter::EndRow() {
  out_.put('\n');
  row_started_ = false;
}

}  // namespace swarmtrack
