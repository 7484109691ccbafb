#pragma once

#include "core/geometry/stereo_rig.h"

#include <QObject>
#include <vtkSmartPointer.h>

class vtkActor;

namespace swarmtrack {

class Document;
class SceneView;

// Draws the rig's two cameras in the SceneView as frustums (a display
// adapter watching the Document), and places the view at a camera.
class RigDisplay : public QObject {
  Q_OBJECT

 public:
  RigDisplay(Document* document, SceneView* view, QObject* parent = nullptr);
  ~RigDisplay() override;

  // False without a metric rig.
  bool hasCameras() const;
  // Looks through a camera: its centre, direction, up and field of view.
  void viewFromCamera(View camera);

 private:
  void rebuild();

  Document* document_;
  SceneView* view_;
  vtkSmartPointer<vtkActor> actors_[2];
};

}  // namespace swarmtrack
