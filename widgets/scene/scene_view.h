#pragma once

#include "widgets/scene/interactive_lod.h"
#include "widgets/scene/vtk_view_widget.h"

#include <Eigen/Core>
#include <QString>
#include <vtkSmartPointer.h>

#include <array>

class vtkActor;
class vtkAxesActor;
class vtkCubeAxesActor;

namespace swarmtrack {

// The thin 3D view of the workspace (Slicer style): background, the working
// volume's box with labelled axes, and camera placement. What is drawn in it
// comes from display adapters (TrackDisplay, RigDisplay) that own their
// actors and watch the Document.
class SceneView : public VtkViewWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);

  // Shows the box [min, max]^3 of the working volume and resets the camera.
  void setVolume(double min_x, double min_y, double min_z, double max_x, double max_y,
                 double max_z);
  // xmin, xmax, ymin, ymax, zmin, zmax.
  std::array<double, 6> volume() const { return volume_; }
  // World units shown on the axes, e.g. "m"; empty for none.
  void setUnits(const QString& units);
  QString units() const { return units_; }

  // Looks at the whole volume from a point in front and above.
  void resetCamera();
  // Looks along +y (front) or down -z (top) at the whole volume.
  void viewFront();
  void viewTop();
  // Places the camera at `center`, looking along `forward` with `up`, with a
  // vertical field of view in degrees: the picture a real camera sees.
  void viewFrom(const Eigen::Vector3d& center, const Eigen::Vector3d& forward,
                const Eigen::Vector3d& up, double view_angle_degrees);
  // Keeps the direction of view and fits the box into the picture.
  void frameBounds(const std::array<double, 6>& bounds);
  // The lines' level of detail while the camera moves.
  const InteractiveLod& interactiveLod() const { return lod_; }

 protected:
  // Until the user moves the camera, a resize fits the framed box again, so
  // the first picture is framed for the widget's real size.
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void renderScaleChanged(double scale) override;

 private:
  void lookAlong(const Eigen::Vector3d& direction, const Eigen::Vector3d& up);
  // Adjusts the moving picture's line detail to the last interaction's frame time.
  void adaptLodBudget();

  // The range of line points the moving picture adapts within: fewer would
  // spoil it, more are drawn only when the machine has time to spare.
  static constexpr vtkIdType kMinimumLodPointBudget = 10000;
  static constexpr vtkIdType kMaximumLodPointBudget = 1600000;

  std::array<double, 6> volume_{0, 1, 0, 1, 0, 1};
  std::array<double, 6> framed_bounds_{0, 1, 0, 1, 0, 1};
  bool refit_on_resize_ = true;
  QString units_;
  InteractiveLod lod_{renderer()};  // lighter lines while the camera moves
  vtkSmartPointer<vtkActor> volume_actor_;
  vtkSmartPointer<vtkAxesActor> axes_actor_;
  vtkSmartPointer<vtkCubeAxesActor> cube_axes_;
};

}  // namespace swarmtrack
