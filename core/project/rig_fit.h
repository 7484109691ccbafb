#pragma once

#include "core/base/error.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/video_source.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>

namespace swarmtrack {

// One camera's images as a rig sees them: the video file or image folder and
// its frame size.
struct CameraImages {
  std::string path;  // video file or image folder, as the user gave it
  cv::Size size;     // frame size in pixels
};

// Does the rig fit the images? The one check for every way a rig meets
// images: the CLI (detect, reconstruct, demo), and in the GUI New Project,
// Open Calibration, the calibration wizard's "Use it in the current project"
// and project files.
//
// Returns, for the first camera whose images differ in size from the rig's
// camera, Error(kValidation) "the left images '<path>' are 640x480 pixels but
// the rig expects 800x800", located at `rig_path`, key
// "cameras[0].image_width" ([1] for the right camera); nullopt when every
// camera that has images fits. A camera without images is not checked.
std::optional<Error> RigImageMismatch(const StereoRig& rig, const std::string& rig_path,
                                      const std::optional<CameraImages>& left,
                                      const std::optional<CameraImages>& right);

// The same for frame sources; a null source is a camera without images.
std::optional<Error> RigImageMismatch(const StereoRig& rig, const std::string& rig_path,
                                      const FrameSource* left, const FrameSource* right);

// Throws RigImageMismatch's error, if any (the CLI's check).
void CheckRigFitsImages(const StereoRig& rig, const std::string& rig_path, const FrameSource* left,
                        const FrameSource* right);

}  // namespace swarmtrack
