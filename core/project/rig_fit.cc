#include "core/project/rig_fit.h"

namespace swarmtrack {
namespace {

std::string SizeText(const cv::Size& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

std::optional<CameraImages> ImagesOf(const FrameSource* source) {
  if (!source) return std::nullopt;
  return CameraImages{source->path(), source->FrameSize()};
}

}  // namespace

std::optional<Error> RigImageMismatch(const StereoRig& rig, const std::string& rig_path,
                                      const std::optional<CameraImages>& left,
                                      const std::optional<CameraImages>& right) {
  const std::optional<CameraImages>* images[2] = {&left, &right};
  for (int index = 0; index < 2; ++index) {
    const std::optional<CameraImages>& camera_images = *images[index];
    if (!camera_images) continue;
    const Camera& camera = rig.camera(index);
    const cv::Size expected(camera.width, camera.height);
    if (camera_images->size == expected) continue;
    return Error(ErrorCode::kValidation,
                 std::string("the ") + (index == 0 ? "left" : "right") + " images '" +
                     camera_images->path + "' are " + SizeText(camera_images->size) +
                     " pixels but the rig expects " + SizeText(expected),
                 {rig_path, 0, "cameras[" + std::to_string(index) + "].image_width"});
  }
  return std::nullopt;
}

std::optional<Error> RigImageMismatch(const StereoRig& rig, const std::string& rig_path,
                                      const FrameSource* left, const FrameSource* right) {
  return RigImageMismatch(rig, rig_path, ImagesOf(left), ImagesOf(right));
}

void CheckRigFitsImages(const StereoRig& rig, const std::string& rig_path, const FrameSource* left,
                        const FrameSource* right) {
  if (std::optional<Error> mismatch = RigImageMismatch(rig, rig_path, left, right)) {
    throw *mismatch;
  }
}

}  // namespace swarmtrack
