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

// Our pixel (top-left origin) to a DLT pixel and back, for a camera of the given height.
Eigen::Vector2d ToDltPixel(const Eigen::Vector2d& pixel, int image_height);
Eigen::Vector2d FromDltPixel(const Eigen::Vector2d& dlt_pixel, int image_height);

// Writes both image positions of every track (NaN where unknown), with the
// rig's image heights for the y flip. Atomic. Throws Error(kInvalidArgument)
// for broken invariants or a frame beyond kMaxFrameIndex, Error(kIo) on failure.
void WriteDltdvXypts(const std::string& path, const TrackSet& tracks, const StereoRig& rig);
// Writes the 3D positions (NaN where unknown). Atomic.
void WriteDltdvXyzpts(const std::string& path, const TrackSet& tracks);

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
