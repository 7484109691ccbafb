#include "widgets/scene_view.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

namespace swarmtrack {

SceneView::SceneView(QWidget* parent) : VtkViewWidget(parent) {
  vtkRenderer* ren = renderer();
  ren->SetBackground(0.11, 0.12, 0.14);
  ren->SetBackground2(0.28, 0.30, 0.34);
  ren->GradientBackgroundOn();

  volume_actor_ = vtkSmartPointer<vtkActor>::New();
  volume_actor_->GetProperty()->SetColor(0.85, 0.85, 0.85);
  volume_actor_->GetProperty()->SetLineWidth(1.0);
  volume_actor_->PickableOff();
  ren->AddActor(volume_actor_);

  axes_actor_ = vtkSmartPointer<vtkAxesActor>::New();
  axes_actor_->SetShaftTypeToCylinder();
  axes_actor_->SetCylinderRadius(0.02);
  axes_actor_->SetConeRadius(0.08);
  axes_actor_->PickableOff();
  for (vtkCaptionActor2D* caption :
       {axes_actor_->GetXAxisCaptionActor2D(), axes_actor_->GetYAxisCaptionActor2D(),
        axes_actor_->GetZAxisCaptionActor2D()}) {
    caption->GetCaptionTextProperty()->SetFontSize(14);
    caption->GetCaptionTextProperty()->ShadowOff();
    caption->GetCaptionTextProperty()->ItalicOff();
  }
  ren->AddActor(axes_actor_);

  setVolume(0, 0, 0, 1, 1, 1);
}

void SceneView::setVolume(double min_x, double min_y, double min_z, double max_x, double max_y,
                          double max_z) {
  vtkNew<vtkOutlineSource> outline;
  outline->SetBounds(min_x, max_x, min_y, max_y, min_z, max_z);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(outline->GetOutputPort());
  volume_actor_->SetMapper(mapper);

  const double size = std::max({max_x - min_x, max_y - min_y, max_z - min_z});
  axes_actor_->SetTotalLength(0.3 * size, 0.3 * size, 0.3 * size);
  axes_actor_->SetPosition(min_x, min_y, min_z);
  resetCamera();
}

void SceneView::resetCamera() {
  vtkRenderer* ren = renderer();
  vtkCamera* camera = ren->GetActiveCamera();
  const double* bounds = volume_actor_->GetBounds();
  const double center[3] = {(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                            (bounds[4] + bounds[5]) / 2};
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0] + 1.6, center[1] - 2.4, center[2] + 1.3);
  camera->SetViewUp(0, 0, 1);
  ren->ResetCamera(bounds);
  ren->ResetCameraClippingRange();
  requestRender();
}

}  // namespace swarmtrack
