#pragma once

#include "core/base/error.h"
#include "core/detection/blob_detector.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/tracks/track_set.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// One camera's frames.
struct ProjectSource {
  std::string path;      // video file or image folder, absolute; empty = none
  int frame_offset = 0;  // leading frames of the file skipped for stereo sync (>= 0)
};

// A `.swarmproj` project (formats.md; the schema is in docs/project-format.md).
// In memory every path is absolute; the file stores them relative to itself.
struct Project {
  // The format this version reads and writes.
  static constexpr int kFormatVersion = 1;

  ProjectSource left;            // left camera's video or image folder
  ProjectSource right;           // right camera's video or image folder
  std::string rig;               // calibration file (any format of formats.md); empty = none
  std::string left_detections;   // detections CSV of the left camera; empty = none
  std::string right_detections;  // detections CSV of the right camera; empty = none
  std::string tracks;            // tracks CSV; empty = none
  std::string ground_truth;      // ground-truth tracks CSV; empty = none
  DetectionOptions detection;    // parameters of Tools > Detect / `swarmtrack detect`
  ReconstructionRunOptions reconstruction;  // method and parameters of Tools > Reconstruct
  FrameIndex current_frame = 0;             // frame shown when the project was saved (>= 0)
  std::vector<TrackId> selection;           // selected tracks when the project was saved
  std::string software_version;  // version of SwarmTrack that wrote the file (information)
  // Recovery files only: the project file this autosave stands for (empty
  // for an untitled project). Stored absolute.
  std::string recovery_of;
};

// The project as JSON text, paths relative to the folder of `project_path`
// (absolute when no relative path exists). Throws Error(kInvalidArgument)
// for options that fail Validate() or a negative frame or offset.
std::string ProjectToJsonText(const Project& project, const std::string& project_path);

// Parses a project file's text; `project_path` names the file in errors and
// anchors the relative paths. Throws Error naming the file and the key (the
// line for JSON syntax errors): kParse for syntax, wrong types, missing or
// unknown keys and unknown names; kValidation for parameters that fail
// Validate(); kUnsupportedVersion for a newer format. Never returns a
// half-filled project.
Project ParseProject(const std::string& text, const std::string& project_path);

// ReadProject = read the file (Error(kFileNotFound) if it cannot be opened) + ParseProject.
Project ReadProject(const std::string& path);
// Writes ProjectToJsonText atomically (temporary file, then rename).
void WriteProject(const std::string& path, const Project& project);

// A project over a simulation folder (core/simulation/simulation_folder.h):
// its rig, detections, rendered frames when present, and the ground truth,
// which also stands as the tracks. Paths absolute; options the defaults.
// Reading it is LoadProjectData's, like any project.
Project ProjectFromSimulationFolder(const std::string& dir);

// The files a project refers to, read and checked.
struct ProjectData {
  std::optional<StereoRig> rig;
  std::shared_ptr<FrameSource> left, right;  // null where the project has no source
  std::optional<DetectionSequence> left_detections, right_detections;
  std::optional<TrackSet> tracks;
  std::optional<TrackSet> ground_truth;
  // The rig does not fit the sources (RigImageMismatch): the data is read
  // all the same, so the GUI can show it read-only until the rig is replaced.
  std::optional<Error> rig_mismatch;
};

// Reads everything the project names, all or nothing: throws the readers'
// located errors. A source whose image size differs from the rig's camera
// is not an error here: it is reported in rig_mismatch.
ProjectData LoadProjectData(const Project& project);

// The data a project holds in memory, for SaveProjectData; null = none. The
// image sources are saved by their paths only (Project::left, right).
struct ProjectDataToSave {
  const StereoRig* rig = nullptr;
  const DetectionSequence* left_detections = nullptr;
  const DetectionSequence* right_detections = nullptr;
  const TrackSet* tracks = nullptr;
  const TrackSet* ground_truth = nullptr;
};

// The files a project keeps beside itself for data that has no file of its
// own: <folder>/<project name without .swarmproj><suffix>.
enum class ProjectSidecar { kRig, kLeftDetections, kRightDetections, kTracks, kGroundTruth };
std::string ProjectSidecarPath(const std::string& project_path, ProjectSidecar sidecar);

// Saves a project and its data at `project_path`, the mirror of
// LoadProjectData. Each piece of `data` whose file `project` names, and
// which exists, is referred to as it is; a piece held only in memory (no
// path, or its file is gone) is written to its ProjectSidecarPath. The
// tracks are the project's own and always written beside it (an empty set
// when data.tracks is null). A path whose data is null is dropped. All or
// nothing: a failed write (or options that fail Validate()) puts back every
// file already replaced and throws the located Error. Returns the project as written, paths
// absolute.
Project SaveProjectData(const std::string& project_path, Project project,
                        const ProjectDataToSave& data);

}  // namespace swarmtrack
