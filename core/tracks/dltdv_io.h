#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

#include <Eigen/Core>

#include <string>

namespace swarmtrack {

// DLTdv8-compatible point files (Hedrick's DLTdv, also read by Argus and
// easyWand workflows), so users can carry on in their MATLAB tools.
//
//   xypts:  pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y,pt2_cam1_X,...
//   xyzpts: pt1_X,pt1_Y,pt1_Z,pt2_X,...
//
// One header row, then one row per frame: data row r (counted from 0) is
// frame r, from frame 0 to the last frame with a point; `NaN` where a point
// is missing. Point k (pt1, pt2, ...) is the k-th exported track in id
// order; DLTdv has no ids, labels, flags or detection indices, so these are
// not written, and import numbers the tracks 0, 1, ... in column order.
// Camera 1 is the left camera, camera 2 the right one.
//
// Image coordinates follow the DLT convention of docs/calibration-formats.md
// (the one ImportDltCoefficients uses), so xypts and a DLT coefficient file
// agree: x is unchanged and y grows upwards from the bottom edge,
// y_dlt = image_height - y (y = our top-left, OpenCV-style pixel).

// DLTdv8 saves and loads a set of files that share a prefix:
// <prefix>xypts.csv, <prefix>xyzpts.csv, <prefix>xyzres.csv and
// <prefix>offsets.csv. We write them as <prefix>_xypts.csv and so on, with
// <prefix>_track_ids.csv beside them: which track pt1, pt2, ... are.
struct DltdvFiles {
  std::string xypts;      // image points, pt<k>_cam<c>_X/Y
  std::string xyzpts;     // 3D points, pt<k>_X/Y/Z
  std::string xyzres;     // reprojection residual per point, pt<k>_dltres
  std::string offsets;    // frame offset per camera, cam<c>_offset (all 0: synchronized)
  std::string track_ids;  // point,track_id,label: pt<k> to the SwarmTrack track
};

// The prefix of a DLTdv8 file set from a name the user typed: a trailing
// ".csv", then a trailing DLTdv8 file name (xypts, xyzpts, xyzres, offsets,
// track_ids) and the '_' or '-' before it are removed, so "run1",
// "run1.csv" and "run1_xypts.csv" all give "run1". Only the file name is
// looked at, never the folders.
std::string DltdvPrefix(const std::string& path);
// The names of the set with `prefix` (as DltdvPrefix returns it).
DltdvFiles DltdvFileNames(const std::string& prefix);

// Our pixel (top-left origin) to a DLT pixel and back, for a camera of the given height.
Eigen::Vector2d ToDltPixel(const Eigen::Vector2d& pixel, int image_height);
Eigen::Vector2d FromDltPixel(const Eigen::Vector2d& dlt_pixel, int image_height);

// Writes both image positions of every track (NaN where unknown), with the
// rig's image heights for the y flip. Atomic. Throws Error(kInvalidArgument)
// for broken invariants or a frame beyond kMaxFrameIndex, Error(kIo) on failure.
void WriteDltdvXypts(const std::string& path, const TrackSet& tracks, const StereoRig& rig);
// Writes the 3D positions (NaN where unknown). Atomic.
void WriteDltdvXyzpts(const std::string& path, const TrackSet& tracks);
// Writes each point's residual in pixels, the root mean square over the two
// cameras of the distance between its image positions and the projections
// of its 3D position (DLTdv's column for the DLT residual, pt<k>_dltres).
// NaN where the point lacks a 3D or an image position, or `rig` is null or
// weak. Atomic; the same rows as WriteDltdvXypts.
void WriteDltdvXyzres(const std::string& path, const TrackSet& tracks, const StereoRig* rig);
// Writes cam1_offset,cam2_offset with 0 on every row (the two cameras are
// synchronized frame by frame), the same rows as WriteDltdvXypts. Atomic.
void WriteDltdvOffsets(const std::string& path, const TrackSet& tracks);
// Writes `point,track_id,label`, one row per track in column order: pt1 is
// the first track of `tracks` (id order). Atomic.
void WriteDltdvTrackIds(const std::string& path, const TrackSet& tracks);

// Reads an xypts file. A point needs X and Y of a camera together. With a
// metric rig, points seen by both cameras are triangulated (their 3D
// positions set); others keep NaN 3D. Throws Error(kParse) naming the file,
// line and column for a header that is not pt<k>_cam<c>_X/Y in order with
// exactly two cameras, bad numbers, half-missing X/Y pairs, or a file with
// no point; Error(kValidation) when a pair does not triangulate.
TrackSet ReadDltdvXypts(const std::string& path, const StereoRig& rig);
// Reads an xyzpts file (pt<k>_X/Y/Z in order; a point's three values all
// numbers or all NaN). With a metric rig (may be null) the image positions
// are the projections of the 3D points.
TrackSet ReadDltdvXyzpts(const std::string& path, const StereoRig* rig = nullptr);

}  // namespace swarmtrack
