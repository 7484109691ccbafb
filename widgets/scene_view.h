#pragma once

#include <vtkSmartPointer.h>

#include "widgets/vtk_view_widget.h"

class vtkActor;
class vtkAxesActor;

namespace swarmtrack {

// The 3D view of the workspace. For now: the unit volume and the world axes.
class SceneView : public VtkViewWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);

  // Shows the box [min, max]^3 of the working volume and resets the camera.
  void setVolume(double min_x, double min_y, double min_z, double max_x, double max_y,
                 double max_z);
  void resetCamera();

 private:
  vtkSmartPointer<vtkActor> volume_actor_;
  vtkSmartPointer<vtkAxesActor> axes_actor_;
};

}  // namespace swarmtrack
