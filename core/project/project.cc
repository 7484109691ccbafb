#include "core/project/project.h"

#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/atomic_file.h"
#include "core/project/options_json.h"
#include "core/project/rig_fit.h"
#include "core/simulation/simulation_folder.h"
#include "core/tracks/tracks_csv.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace swarmtrack {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormatName = "swarmtrack-project";

fs::path ProjectFolder(const std::string& project_path) {
  return fs::absolute(fs::path(project_path)).lexically_normal().parent_path();
}

// "a/b/" and "a/b" name the same folder; keep the root's slash.
fs::path WithoutTrailingSlash(fs::path path) {
  std::string text = path.generic_string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  return fs::path(text);
}

std::string RelativeTo(const fs::path& folder, const std::string& path) {
  const fs::path absolute = WithoutTrailingSlash(fs::absolute(fs::path(path)).lexically_normal());
  const fs::path relative = absolute.lexically_relative(folder);
  return relative.empty() ? absolute.generic_string() : relative.generic_string();
}

std::string Resolve(const fs::path& folder, const std::string& stored) {
  const fs::path path(stored);
  const fs::path absolute = path.is_absolute() ? path : folder / path;
  return WithoutTrailingSlash(absolute.lexically_normal()).string();
}

// 1-based line of a byte offset, for JSON syntax errors.
int LineOf(const std::string& text, size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + byte, '\n'));
}

// nlohmann reports a number too large for a double (out_of_range.406) without
// a position; its message quotes the number, so look for that text.
size_t OffsetOfQuotedText(const std::string& text, const std::string& message) {
  const size_t open = message.find('\'');
  const size_t close = message.rfind('\'');
  if (open == std::string::npos || close <= open) return 0;
  const size_t at = text.find(message.substr(open + 1, close - open - 1));
  return at == std::string::npos ? 0 : at;
}

// Reading: every accessor names the key path it failed at.
class Reader {
 public:
  Reader(std::string file, fs::path folder) : file_(std::move(file)), folder_(std::move(folder)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& message,
                         ErrorCode code = ErrorCode::kParse) const {
    throw Error(code, message, {file_, 0, key});
  }

  static std::string Join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

  void RequireObject(const json& value, const std::string& where) const {
    if (!value.is_object())
      Fail(where, std::string("expected an object, found ") + value.type_name());
  }

  // Fails on keys the schema does not know, so a typo is never ignored.
  void OnlyKeys(const json& object, const std::string& where,
                const std::set<std::string>& known) const {
    for (const auto& item : object.items()) {
      if (!known.count(item.key())) {
        std::string list;
        for (const std::string& key : known) list += (list.empty() ? "" : ", ") + key;
        Fail(Join(where, item.key()), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  const json& Require(const json& object, const std::string& key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) Fail(Join(where, key), "missing key");
    return *it;
  }

  const json* Optional(const json& object, const std::string& key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  int64_t Integer(const json& value, const std::string& key) const {
    if (!value.is_number_integer()) {
      Fail(key, std::string("expected an integer, found ") + value.type_name());
    }
    if (value.is_number_unsigned() &&
        value.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      Fail(key, "the integer " + value.dump() + " is out of range");
    }
    return value.get<int64_t>();
  }

  int NonNegativeInt(const json& value, const std::string& key) const {
    const int64_t number = Integer(value, key);
    if (number < 0 || number > kMaxFrameIndex) {
      Fail(key, "expected an integer in [0, " + std::to_string(kMaxFrameIndex) + "], found " +
                    std::to_string(number));
    }
    return static_cast<int>(number);
  }

  std::string String(const json& value, const std::string& key) const {
    if (!value.is_string()) Fail(key, std::string("expected a string, found ") + value.type_name());
    return value.get<std::string>();
  }

  // A path relative to the project file (or absolute), or null for none.
  std::string Path(const json& value, const std::string& key) const {
    if (value.is_null()) return {};
    if (!value.is_string()) {
      Fail(key, std::string("expected a path (a string) or null, found ") + value.type_name());
    }
    const std::string text = value.get<std::string>();
    if (text.empty()) Fail(key, "expected a path or null, found an empty string");
    return Resolve(folder_, text);
  }

  ProjectSource Source(const json& value, const std::string& key) const {
    ProjectSource source;
    if (value.is_null()) return source;
    RequireObject(value, key);
    OnlyKeys(value, key, {"path", "frame_offset"});
    source.path = Path(Require(value, "path", key), Join(key, "path"));
    if (source.path.empty()) Fail(Join(key, "path"), "expected a path; write null for no source");
    if (const json* offset = Optional(value, "frame_offset")) {
      source.frame_offset = NonNegativeInt(*offset, Join(key, "frame_offset"));
    }
    return source;
  }

  void CheckVersion(const json& root) const {
    const std::string format = String(Require(root, "format", ""), "format");
    if (format != kFormatName) {
      Fail("format", "expected \"" + std::string(kFormatName) + "\", found \"" + format + "\"");
    }
    const int64_t version = Integer(Require(root, "version", ""), "version");
    if (version < 1)
      Fail("version", "expected a format version >= 1, found " + std::to_string(version));
    if (version > Project::kFormatVersion) {
      const std::string name = fs::path(file_).filename().string();
      Fail("version",
           name + " was written by a newer SwarmTrack (format " + std::to_string(version) +
               "); this version reads format " + std::to_string(Project::kFormatVersion),
           ErrorCode::kUnsupportedVersion);
    }
  }

  Project Read(const json& root) const {
    RequireObject(root, "");
    CheckVersion(root);
    OnlyKeys(root, "",
             {"format", "version", "software", "inputs", "tracks", "ground_truth", "detection",
              "reconstruction", "view", "recovery_of"});
    Project project;
    if (const json* software = Optional(root, "software")) {
      RequireObject(*software, "software");
      if (const json* version = Optional(*software, "version")) {
        project.software_version = String(*version, "software.version");
      }
    }
    const json& inputs = Require(root, "inputs", "");
    RequireObject(inputs, "inputs");
    OnlyKeys(inputs, "inputs", {"left", "right", "rig", "left_detections", "right_detections"});
    project.left = Source(Require(inputs, "left", "inputs"), "inputs.left");
    project.right = Source(Require(inputs, "right", "inputs"), "inputs.right");
    project.rig = Path(Require(inputs, "rig", "inputs"), "inputs.rig");
    if (const json* path = Optional(inputs, "left_detections")) {
      project.left_detections = Path(*path, "inputs.left_detections");
    }
    if (const json* path = Optional(inputs, "right_detections")) {
      project.right_detections = Path(*path, "inputs.right_detections");
    }
    project.tracks = Path(Require(root, "tracks", ""), "tracks");
    if (const json* path = Optional(root, "ground_truth")) {
      project.ground_truth = Path(*path, "ground_truth");
    }
    project.detection =
        DetectionOptionsTable().FromJson(Require(root, "detection", ""), file_, "detection");
    project.reconstruction = ReconstructionRunOptionsTable().FromJson(
        Require(root, "reconstruction", ""), file_, "reconstruction");
    if (const json* view = Optional(root, "view")) {
      RequireObject(*view, "view");
      OnlyKeys(*view, "view", {"current_frame", "selection"});
      if (const json* frame = Optional(*view, "current_frame")) {
        project.current_frame = NonNegativeInt(*frame, "view.current_frame");
      }
      if (const json* selection = Optional(*view, "selection")) {
        if (!selection->is_array()) {
          Fail("view.selection",
               std::string("expected an array of track ids, found ") + selection->type_name());
        }
        for (size_t i = 0; i < selection->size(); ++i) {
          project.selection.push_back(
              Integer((*selection)[i], "view.selection[" + std::to_string(i) + "]"));
        }
      }
    }
    if (const json* original = Optional(root, "recovery_of")) {
      project.recovery_of = Path(*original, "recovery_of");
    }
    return project;
  }

 private:
  std::string file_;
  fs::path folder_;
};

using OrderedJson = nlohmann::ordered_json;

OrderedJson PathOrNull(const fs::path& folder, const std::string& path) {
  return path.empty() ? OrderedJson(nullptr) : OrderedJson(RelativeTo(folder, path));
}

OrderedJson SourceToJson(const fs::path& folder, const ProjectSource& source) {
  if (source.path.empty()) return nullptr;
  return {{"path", RelativeTo(folder, source.path)}, {"frame_offset", source.frame_offset}};
}

void CheckWritable(const Project& project, const std::string& project_path) {
  auto fail = [&](const std::string& key, const std::string& message) {
    throw Error(ErrorCode::kInvalidArgument, message, {project_path, 0, key});
  };
  auto join = [](const std::vector<std::string>& problems) {
    std::string text;
    for (const std::string& problem : problems) text += (text.empty() ? "" : "; ") + problem;
    return text;
  };
  if (const auto problems = project.detection.Validate(); !problems.empty()) {
    fail("detection", join(problems));
  }
  if (const auto problems = project.reconstruction.Validate(); !problems.empty()) {
    fail("reconstruction", join(problems));
  }
  if (project.current_frame < 0) fail("view.current_frame", "must be >= 0");
  if (project.left.frame_offset < 0) fail("inputs.left.frame_offset", "must be >= 0");
  if (project.right.frame_offset < 0) fail("inputs.right.frame_offset", "must be >= 0");
}

}  // namespace

std::string ProjectToJsonText(const Project& project, const std::string& project_path) {
  CheckWritable(project, project_path);
  const fs::path folder = ProjectFolder(project_path);
  OrderedJson root;
  root["format"] = kFormatName;
  root["version"] = Project::kFormatVersion;
  root["software"] = {{"name", "SwarmTrack"}, {"version", project.software_version}};
  root["inputs"] = {{"left", SourceToJson(folder, project.left)},
                    {"right", SourceToJson(folder, project.right)},
                    {"rig", PathOrNull(folder, project.rig)},
                    {"left_detections", PathOrNull(folder, project.left_detections)},
                    {"right_detections", PathOrNull(folder, project.right_detections)}};
  root["tracks"] = PathOrNull(folder, project.tracks);
  root["ground_truth"] = PathOrNull(folder, project.ground_truth);
  root["detection"] = DetectionOptionsTable().ToJson(project.detection);
  root["reconstruction"] = ReconstructionRunOptionsTable().ToJson(project.reconstruction);
  root["view"] = {{"current_frame", project.current_frame}, {"selection", project.selection}};
  if (!project.recovery_of.empty()) {
    root["recovery_of"] = fs::absolute(project.recovery_of).lexically_normal().generic_string();
  }
  return root.dump(2) + "\n";
}

Project ParseProject(const std::string& text, const std::string& project_path) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& error) {
    throw Error(ErrorCode::kParse, "not valid JSON (" + std::string(error.what()) + ")",
                {project_path, LineOf(text, error.byte == 0 ? 0 : error.byte - 1), ""});
  } catch (const json::out_of_range& error) {
    throw Error(ErrorCode::kParse, "not valid JSON (" + std::string(error.what()) + ")",
                {project_path, LineOf(text, OffsetOfQuotedText(text, error.what())), ""});
  }
  return Reader(project_path, ProjectFolder(project_path)).Read(root);
}

Project ReadProject(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kFileNotFound, "cannot open the project file", {path, 0, ""});
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(ErrorCode::kIo, "reading the project file failed", {path, 0, ""});
  return ParseProject(text.str(), path);
}

void WriteProject(const std::string& path, const Project& project) {
  const std::string text = ProjectToJsonText(project, path);
  WriteFileAtomically(path, [&](std::ostream& out) { out << text; });
}

ProjectData LoadProjectData(const Project& project) {
  ProjectData data;
  if (!project.rig.empty()) data.rig = ReadRig(project.rig);
  for (View view : {View::kLeft, View::kRight}) {
    const ProjectSource& source = view == View::kLeft ? project.left : project.right;
    if (source.path.empty()) continue;
    FrameSourceOptions options;
    options.frame_offset = source.frame_offset;
    (view == View::kLeft ? data.left : data.right) = OpenFrameSource(source.path, options);
  }
  if (!project.left_detections.empty()) {
    data.left_detections = ReadDetectionsCsv(project.left_detections);
  }
  if (!project.right_detections.empty()) {
    data.right_detections = ReadDetectionsCsv(project.right_detections);
  }
  if (!project.tracks.empty()) data.tracks = ReadTracksCsv(project.tracks);
  if (!project.ground_truth.empty()) data.ground_truth = ReadTracksCsv(project.ground_truth);
  if (data.rig) {
    data.rig_mismatch = RigImageMismatch(*data.rig, project.rig, data.left.get(), data.right.get());
  }
  return data;
}

std::string ProjectSidecarPath(const std::string& project_path, ProjectSidecar sidecar) {
  const char* suffix = "";
  switch (sidecar) {
    case ProjectSidecar::kRig:
      suffix = ".rig.yml";
      break;
    case ProjectSidecar::kLeftDetections:
      suffix = ".left-detections.csv";
      break;
    case ProjectSidecar::kRightDetections:
      suffix = ".right-detections.csv";
      break;
    case ProjectSidecar::kTracks:
      suffix = ".tracks.csv";
      break;
    case ProjectSidecar::kGroundTruth:
      suffix = ".truth.csv";
      break;
  }
  const std::filesystem::path file = std::filesystem::absolute(project_path).lexically_normal();
  return (file.parent_path() / (file.stem().string() + suffix)).string();
}

Project SaveProjectData(const std::string& project_path, Project project,
                        const ProjectDataToSave& data) {
  // Until Commit(), a failure puts back the data files already replaced.
  FileGroupReplacement files;
  const auto save = [&](std::string* path, bool present, ProjectSidecar sidecar,
                        const std::function<void(const std::string&)>& write) {
    if (!present) {
      path->clear();
      return;
    }
    if (!path->empty() && std::filesystem::exists(*path)) return;
    *path = ProjectSidecarPath(project_path, sidecar);
    files.Keep(*path);
    write(*path);
  };
  save(&project.rig, data.rig != nullptr, ProjectSidecar::kRig,
       [&](const std::string& path) { WriteRig(path, *data.rig); });
  save(&project.left_detections, data.left_detections && !data.left_detections->frames.empty(),
       ProjectSidecar::kLeftDetections,
       [&](const std::string& path) { WriteDetectionsCsv(path, *data.left_detections); });
  save(&project.right_detections, data.right_detections && !data.right_detections->frames.empty(),
       ProjectSidecar::kRightDetections,
       [&](const std::string& path) { WriteDetectionsCsv(path, *data.right_detections); });
  save(&project.ground_truth, data.ground_truth && !data.ground_truth->empty(),
       ProjectSidecar::kGroundTruth,
       [&](const std::string& path) { WriteTracksCsv(path, *data.ground_truth); });
  // The tracks are the project's own: always written beside it.
  project.tracks.clear();
  save(&project.tracks, true, ProjectSidecar::kTracks, [&](const std::string& path) {
    WriteTracksCsv(path, data.tracks ? *data.tracks : TrackSet());
  });
  files.Keep(project_path);
  WriteProject(project_path, project);
  files.Commit();
  return project;
}

Project ProjectFromSimulationFolder(const std::string& dir) {
  using L = SimulationFolderLayout;
  const std::filesystem::path root = std::filesystem::absolute(dir).lexically_normal();
  const auto file = [&root](const char* name) { return (root / name).string(); };
  Project project;
  project.rig = file(L::kRig);
  project.left_detections = file(L::kLeftDetections);
  project.right_detections = file(L::kRightDetections);
  project.ground_truth = file(L::kTruth);
  project.tracks = file(L::kTruth);
  if (std::filesystem::is_directory(root / L::kLeftFrames) &&
      std::filesystem::is_directory(root / L::kRightFrames)) {
    project.left.path = file(L::kLeftFrames);
    project.right.path = file(L::kRightFrames);
  }
  return project;
}

}  // namespace swarmtrack
