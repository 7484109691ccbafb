#include "core/tracks/tracks_json.h"

#include "core/base/error.h"
#include "core/io/atomic_file.h"
#include "core/io/detections.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace swarmtrack {
namespace {

using nlohmann::json;

constexpr int kJsonVersion = 1;
constexpr const char* kFormatName = "swarmtrack-tracks";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// nlohmann reports a number too large for a double (out_of_range.406) without
// a position; its message quotes the number, so look for that text.
size_t OffsetOfQuotedText(const std::string& text, const std::string& message) {
  const size_t open = message.find('\'');
  const size_t close = message.rfind('\'');
  if (open == std::string::npos || close <= open) return 0;
  const size_t at = text.find(message.substr(open + 1, close - open - 1));
  return at == std::string::npos ? 0 : at;
}

int LineOf(const std::string& text, size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + byte, '\n'));
}

template <typename Derived>
json ToArray(const Eigen::MatrixBase<Derived>& m) {
  json array = json::array();
  // Row-major, as written in formats.md.
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c) array.push_back(m(r, c));
  }
  return array;
}

template <int N>
json OptionalVector(const Eigen::Matrix<double, N, 1>& v) {
  return v.hasNaN() ? json(nullptr) : ToArray(v);
}

json FlagWords(uint8_t flags) {
  json words = json::array();
  for (const PointFlagWord& word : kPointFlagWords) {
    if (flags & word.flag) words.push_back(word.word);
  }
  return words;
}

json CameraToJson(const Camera& camera) {
  return {{"name", camera.name},    {"image_width", camera.width},  {"image_height", camera.height},
          {"K", ToArray(camera.K)}, {"dist", ToArray(camera.dist)}, {"R", ToArray(camera.R)},
          {"t", ToArray(camera.t)}};
}

json RigToJson(const StereoRig& rig) {
  return {{"units", rig.units},
          {"weak", rig.weak},
          {"F", ToArray(rig.F)},
          {"cameras", json::array({CameraToJson(rig.left), CameraToJson(rig.right)})}};
}

// Reading: every accessor names the key path it failed at.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw Error(ErrorCode::kParse, message, {path_, 0, key});
  }

  const json& Require(const json& object, const std::string& key, const std::string& where) const {
    if (!object.is_object()) Fail(where, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) Fail(Join(where, key), "missing key");
    return *it;
  }

  static std::string Join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

  double Number(const json& value, const std::string& key) const {
    if (!value.is_number()) Fail(key, "expected a number, found " + std::string(value.type_name()));
    const double number = value.get<double>();
    if (!std::isfinite(number)) Fail(key, "expected a finite number");
    return number;
  }

  int64_t Integer(const json& value, const std::string& key) const {
    if (!value.is_number_integer()) {
      Fail(key, "expected an integer, found " + std::string(value.type_name()));
    }
    return value.get<int64_t>();
  }

  std::string String(const json& value, const std::string& key) const {
    if (!value.is_string()) Fail(key, "expected a string, found " + std::string(value.type_name()));
    return value.get<std::string>();
  }

  template <int R, int C>
  Eigen::Matrix<double, R, C> Matrix(const json& value, const std::string& key) const {
    if (!value.is_array() || value.size() != static_cast<size_t>(R * C)) {
      Fail(key, "expected an array of " + std::to_string(R * C) + " numbers");
    }
    Eigen::Matrix<double, R, C> m;
    for (int r = 0; r < R; ++r) {
      for (int c = 0; c < C; ++c) {
        m(r, c) = Number(value[r * C + c], key + "[" + std::to_string(r * C + c) + "]");
      }
    }
    return m;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> OptionalVector(const json& point, const std::string& name,
                                             const std::string& where) const {
    const auto it = point.find(name);
    if (it == point.end() || it->is_null()) {
      return Eigen::Matrix<double, N, 1>::Constant(kNaN);
    }
    return Matrix<N, 1>(*it, Join(where, name));
  }

  Camera ReadCamera(const json& value, const std::string& where) const {
    Camera camera;
    camera.name = String(Require(value, "name", where), Join(where, "name"));
    camera.width =
        static_cast<int>(Integer(Require(value, "image_width", where), Join(where, "image_width")));
    camera.height = static_cast<int>(
        Integer(Require(value, "image_height", where), Join(where, "image_height")));
    if (camera.width <= 0 || camera.height <= 0) Fail(where, "image size must be positive");
    camera.K = Matrix<3, 3>(Require(value, "K", where), Join(where, "K"));
    camera.dist = Matrix<5, 1>(Require(value, "dist", where), Join(where, "dist"));
    camera.R = Matrix<3, 3>(Require(value, "R", where), Join(where, "R"));
    camera.t = Matrix<3, 1>(Require(value, "t", where), Join(where, "t"));
    return camera;
  }

  StereoRig ReadRig(const json& value) const {
    StereoRig rig;
    rig.units = String(Require(value, "units", "rig"), "rig.units");
    const json& weak = Require(value, "weak", "rig");
    if (!weak.is_boolean()) Fail("rig.weak", "expected true or false");
    rig.weak = weak.get<bool>();
    rig.F = Matrix<3, 3>(Require(value, "F", "rig"), "rig.F");
    const json& cameras = Require(value, "cameras", "rig");
    if (!cameras.is_array() || cameras.size() != 2) {
      Fail("rig.cameras", "expected an array of two cameras (left, right)");
    }
    rig.left = ReadCamera(cameras[0], "rig.cameras[0]");
    rig.right = ReadCamera(cameras[1], "rig.cameras[1]");
    return rig;
  }

  uint8_t Flags(const json& point, const std::string& where) const {
    const auto it = point.find("flags");
    if (it == point.end()) return 0;
    const std::string key = Join(where, "flags");
    if (!it->is_array()) Fail(key, "expected an array of flag words");
    uint8_t flags = 0;
    for (const json& word : *it) {
      const std::string text = String(word, key);
      if (const std::optional<PointFlag> flag = ParsePointFlag(text)) {
        flags |= *flag;
      } else {
        Fail(key, "unknown flag '" + text + "'; expected " + PointFlagWordList());
      }
    }
    return flags;
  }

  int Index(const json& point, const std::string& name, bool has_pixel,
            const std::string& where) const {
    const auto it = point.find(name);
    if (it == point.end()) return -1;
    const std::string key = Join(where, name);
    const int64_t index = Integer(*it, key);
    if (index < -1 || index > std::numeric_limits<int>::max()) {
      Fail(key, "expected a detection index >= 0, or -1 for none");
    }
    if (index >= 0 && !has_pixel) Fail(key, "a detection index needs its image position");
    return static_cast<int>(index);
  }

  TrackSet ReadTracks(const json& value) const {
    if (!value.is_array()) Fail("tracks", "expected an array of tracks");
    TrackSet tracks;
    for (size_t i = 0; i < value.size(); ++i) {
      const std::string where = "tracks[" + std::to_string(i) + "]";
      const json& object = value[i];
      Track track;
      track.id = Integer(Require(object, "id", where), Join(where, "id"));
      if (object.contains("label")) track.label = String(object["label"], Join(where, "label"));
      const json& points = Require(object, "points", where);
      if (!points.is_array() || points.empty()) {
        Fail(Join(where, "points"), "expected a non-empty array of points");
      }
      for (size_t j = 0; j < points.size(); ++j) {
        const std::string at = where + ".points[" + std::to_string(j) + "]";
        const json& p = points[j];
        TrackPoint point;
        const int64_t frame = Integer(Require(p, "frame", at), Join(at, "frame"));
        if (frame < 0 || frame > kMaxFrameIndex) {
          Fail(Join(at, "frame"),
               "expected a frame in [0, " + std::to_string(kMaxFrameIndex) + "]");
        }
        point.frame = static_cast<FrameIndex>(frame);
        if (!track.points.empty() && point.frame <= track.points.back().frame) {
          Fail(Join(at, "frame"), "frames must increase within a track; frame " +
                                      std::to_string(point.frame) + " follows frame " +
                                      std::to_string(track.points.back().frame));
        }
        point.position = OptionalVector<3>(p, "position", at);
        point.left = OptionalVector<2>(p, "left", at);
        point.right = OptionalVector<2>(p, "right", at);
        if (!point.HasPosition() && !point.HasLeft() && !point.HasRight()) {
          Fail(at, "the point has no position, left or right");
        }
        point.left_index = Index(p, "left_index", point.HasLeft(), at);
        point.right_index = Index(p, "right_index", point.HasRight(), at);
        point.flags = Flags(p, at);
        track.points.push_back(point);
      }
      if (tracks.Find(track.id) != nullptr) {
        Fail(Join(where, "id"), "duplicate track id " + std::to_string(track.id));
      }
      tracks.Add(std::move(track));
    }
    return tracks;
  }

 private:
  std::string path_;
};

}  // namespace

json TracksToJson(const TrackSet& tracks, const TracksMetadata& metadata) {
  json track_array = json::array();
  for (const Track& track : tracks.tracks()) {
    json points = json::array();
    for (const TrackPoint& point : track.points) {
      points.push_back({{"frame", point.frame},
                        {"position", OptionalVector(point.position)},
                        {"left", OptionalVector(point.left)},
                        {"right", OptionalVector(point.right)},
                        {"left_index", point.left_index},
                        {"right_index", point.right_index},
                        {"flags", FlagWords(point.flags)}});
    }
    track_array.push_back(
        {{"id", track.id}, {"label", track.label}, {"points", std::move(points)}});
  }
  return {{"format", kFormatName},
          {"version", kJsonVersion},
          {"software", {{"name", "SwarmTrack"}, {"version", metadata.software_version}}},
          {"units", metadata.units},
          {"rig", metadata.rig ? RigToJson(*metadata.rig) : json(nullptr)},
          {"parameters", metadata.parameters},
          {"tracks", std::move(track_array)}};
}

void WriteTracksJson(const std::string& path, const TrackSet& tracks,
                     const TracksMetadata& metadata) {
  const std::vector<std::string> problems = tracks.CheckInvariants();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front(), {path, 0, ""});
  for (const Track& track : tracks.tracks()) {
    for (const TrackPoint& point : track.points) {
      const bool partly = [&] {
        for (const Eigen::VectorXd& v :
             {Eigen::VectorXd(point.position), Eigen::VectorXd(point.left),
              Eigen::VectorXd(point.right)}) {
          if (v.hasNaN() && !v.array().isNaN().all()) return true;
          if (!v.hasNaN() && !v.allFinite()) return true;
        }
        return false;
      }();
      if (partly) {
        throw Error(ErrorCode::kInvalidArgument,
                    "track " + std::to_string(track.id) + " frame " + std::to_string(point.frame) +
                        ": a position is partly unknown or infinite",
                    {path, 0, ""});
      }
    }
  }
  const json document = TracksToJson(tracks, metadata);
  WriteFileAtomically(path, [&](std::ostream& out) { out << document.dump(1) << "\n"; });
}

TracksJson ReadTracksJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kFileNotFound, "cannot open the file", {path, 0, ""});
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& error) {
    throw Error(ErrorCode::kParse, std::string("invalid JSON: ") + error.what(),
                {path, LineOf(text, error.byte), ""});
  } catch (const json::out_of_range& error) {
    throw Error(ErrorCode::kParse, std::string("invalid JSON: ") + error.what(),
                {path, LineOf(text, OffsetOfQuotedText(text, error.what())), ""});
  }
  const Reader reader(path);
  if (!document.is_object()) reader.Fail("", "expected a JSON object");
  if (reader.String(reader.Require(document, "format", ""), "format") != kFormatName) {
    reader.Fail("format", std::string("expected \"") + kFormatName + "\"");
  }
  const int64_t version = reader.Integer(reader.Require(document, "version", ""), "version");
  if (version > kJsonVersion) {
    throw Error(ErrorCode::kUnsupportedVersion,
                "format version " + std::to_string(version) +
                    " was written by a newer SwarmTrack; this one reads up to version " +
                    std::to_string(kJsonVersion),
                {path, 0, "version"});
  }
  if (version < 1) reader.Fail("version", "expected a version >= 1");
  TracksJson result;
  const json& software = reader.Require(document, "software", "");
  result.metadata.software_version =
      reader.String(reader.Require(software, "version", "software"), "software.version");
  result.metadata.units = reader.String(reader.Require(document, "units", ""), "units");
  const json& rig = reader.Require(document, "rig", "");
  if (!rig.is_null()) result.metadata.rig = reader.ReadRig(rig);
  if (document.contains("parameters")) {
    if (!document["parameters"].is_object()) reader.Fail("parameters", "expected an object");
    result.metadata.parameters = document["parameters"];
  }
  result.tracks = reader.ReadTracks(reader.Require(document, "tracks", ""));
  return result;
}

}  // namespace swarmtrack
