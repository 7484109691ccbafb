#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace swarmtrack {

// One node of an OpenCV FileStorage document (YAML, XML or JSON), read with
// parsers made for untrusted input (yaml-cpp, pugixml, nlohmann-json) rather
// than cv::FileStorage, whose parsers hang or crash on some corrupt files.
// The tree has the shape cv::FileNode gives: maps keep their key order,
// `!!opencv-matrix` (YAML) and `type_id="opencv-matrix"` (XML, JSON) maps
// carry the tag "opencv-matrix", and a plain scalar that reads as a number is
// an integer or a real, as OpenCV types them.
class StorageNode {
 public:
  enum class Kind { kNone, kInt, kReal, kString, kSeq, kMap };

  StorageNode() = default;
  static StorageNode Int(int64_t value, int line);
  static StorageNode Real(double value, int line);
  static StorageNode String(std::string value, int line);
  static StorageNode Seq(int line);
  static StorageNode Map(int line);

  Kind kind() const { return kind_; }
  bool IsNone() const { return kind_ == Kind::kNone; }
  bool IsInt() const { return kind_ == Kind::kInt; }
  bool IsReal() const { return kind_ == Kind::kReal; }
  bool IsNumber() const { return IsInt() || IsReal(); }
  bool IsString() const { return kind_ == Kind::kString; }
  bool IsSeq() const { return kind_ == Kind::kSeq; }
  bool IsMap() const { return kind_ == Kind::kMap; }

  // Scalar values; AsReal() also reads integers. Other kinds give 0 or "".
  int64_t AsInt() const { return int_; }
  double AsReal() const { return IsInt() ? static_cast<double>(int_) : real_; }
  const std::string& AsString() const { return string_; }

  // Elements of a sequence, or values of a map; 0 for scalars.
  size_t size() const { return children_.size(); }
  // The element `index` of a sequence; a None node past the end or for
  // other kinds.
  const StorageNode& operator[](size_t index) const;
  // The value of `key` in a map; a None node when absent or not a map.
  const StorageNode& operator[](const std::string& key) const;
  const std::vector<StorageNode>& children() const { return children_; }
  // A map's keys in file order.
  const std::vector<std::string>& keys() const { return keys_; }

  // "opencv-matrix" for OpenCV matrices, "" otherwise.
  const std::string& tag() const { return tag_; }
  void set_tag(std::string tag) { tag_ = std::move(tag); }
  // 1-based line in the file, 0 where the parser gives none (JSON).
  int line() const { return line_; }

  // Adds an element to a sequence.
  StorageNode& Append(StorageNode child);
  // Adds a key to a map; a key given twice keeps its first value, as
  // cv::FileStorage does.
  void Insert(std::string key, StorageNode value);

  // A short phrase for error messages: "a list", "a string", "nothing".
  const char* KindName() const;

 private:
  Kind kind_ = Kind::kNone;
  int64_t int_ = 0;
  double real_ = 0.0;
  std::string string_;
  std::string tag_;
  int line_ = 0;
  std::vector<StorageNode> children_;
  std::vector<std::string> keys_;  // parallel to children_ for maps
};

// Largest calibration file read: a rig of 8 cameras is a few kilobytes, so
// anything much larger is the wrong file.
constexpr int64_t kMaxStorageFileBytes = 16 << 20;
// Deepest nesting of maps and lists (a rig nests 4 deep).
constexpr int kMaxStorageDepth = 64;

// Reads `path` as OpenCV FileStorage text, choosing the parser from its
// start: "%YAML" (YAML 1.0 as OpenCV writes it), "<" (XML, root
// <opencv_storage>) or "{" (JSON). Throws Error naming the file and, where the
// parser knows it, the line: missing or unreadable file, a directory, an
// empty, binary (NUL byte) or oversized file, a syntax error, nesting deeper
// than kMaxStorageDepth, YAML aliases, or a top level that is not a map.
// Returns the top-level map.
StorageNode ReadStorageFile(const std::string& path);
// The same for text in memory; `path` only names it in errors.
StorageNode ParseStorageText(const std::string& text, const std::string& path);

}  // namespace swarmtrack
