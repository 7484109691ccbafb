#include "widgets/scene/scene_view.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCubeAxesActor.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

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
    // By default the caption text scales to fill its box, which made the
    // letters huge; a fixed font size keeps them legible and small.
    caption->GetTextActor()->SetTextScaleModeToNone();
    caption->GetCaptionTextProperty()->SetFontSize(13);
    caption->GetCaptionTextProperty()->BoldOff();
    caption->GetCaptionTextProperty()->ShadowOff();
    caption->GetCaptionTextProperty()->ItalicOff();
  }
  ren->AddActor(axes_actor_);

  cube_axes_ = vtkSmartPointer<vtkCubeAxesActor>::New();
  cube_axes_->SetCamera(ren->GetActiveCamera());
  cube_axes_->SetFlyModeToOuterEdges();
  cube_axes_->SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
  cube_axes_->DrawXGridlinesOff();
  renderScaleChanged(1.0);
  for (int axis = 0; axis < 3; ++axis) {
    cube_axes_->GetTitleTextProperty(axis)->SetColor(0.9, 0.9, 0.9);
    cube_axes_->GetLabelTextProperty(axis)->SetColor(0.75, 0.75, 0.75);
  }
  cube_axes_->GetXAxesLinesProperty()->SetColor(0.6, 0.6, 0.6);
  cube_axes_->GetYAxesLinesProperty()->SetColor(0.6, 0.6, 0.6);
  cube_axes_->GetZAxesLinesProperty()->SetColor(0.6, 0.6, 0.6);
  cube_axes_->PickableOff();
  ren->AddActor(cube_axes_);

  setUnits(QString());
  setVolume(0, 0, 0, 1, 1, 1);
  connect(this, &VtkViewWidget::interactionStarted, this, [this] {
    adaptLodBudget();
    lod_.Begin();
  });
  connect(this, &VtkViewWidget::interactionFinished, this, [this] { lod_.End(); });
}

void SceneView::renderScaleChanged(double scale) {
  // The axes' text is sized in render pixels.
  cube_axes_->SetScreenSize(9.0 * scale);
  cube_axes_->SetLabelOffset(12.0 * scale);
  cube_axes_->SetTitleOffset(18.0 * scale);
}

void SceneView::adaptLodBudget() {
  const double seconds = lastInteractiveFrameSeconds();
  if (seconds <= 0 || interactiveFrameSeconds() <= 0) return;
  // The resolution adapts within a drag; the lines' detail adapts between
  // drags, once the resolution alone could not reach the frame time or had
  // time to spare at full resolution.
  const double budget = interactivePaintBudgetSeconds();
  if (seconds > budget && interactionRenderScale() <= kMinimumInteractionRenderScale) {
    lod_.setPointBudget(std::max(lod_.pointBudget() / 2, kMinimumLodPointBudget));
  } else if (seconds < 0.5 * budget && interactionRenderScale() >= 1.0) {
    lod_.setPointBudget(std::min<vtkIdType>(2 * lod_.pointBudget(), kMaximumLodPointBudget));
  }
}

void SceneView::setUnits(const QString& units) {
  units_ = units;
  const QString suffix = units.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(units);
  cube_axes_->SetXTitle(("X" + suffix).toUtf8().constData());
  cube_axes_->SetYTitle(("Y" + suffix).toUtf8().constData());
  cube_axes_->SetZTitle(("Z" + suffix).toUtf8().constData());
  requestRender();
}

void SceneView::setVolume(double min_x, double min_y, double min_z, double max_x, double max_y,
                          double max_z) {
  volume_ = {min_x, max_x, min_y, max_y, min_z, max_z};
  vtkNew<vtkOutlineSource> outline;
  outline->SetBounds(volume_.data());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(outline->GetOutputPort());
  volume_actor_->SetMapper(mapper);
  cube_axes_->SetBounds(volume_.data());

  const double size = std::max({max_x - min_x, max_y - min_y, max_z - min_z});
  axes_actor_->SetTotalLength(0.15 * size, 0.15 * size, 0.15 * size);
  axes_actor_->SetPosition(min_x, min_y, min_z);
  resetCamera();
}

void SceneView::resetCamera() {
  lookAlong(Eigen::Vector3d(-1.6, 2.4, -1.3), Eigen::Vector3d(0, 0, 1));
}

void SceneView::viewFront() { lookAlong(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)); }

void SceneView::viewTop() { lookAlong(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, 0)); }

void SceneView::lookAlong(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
  vtkCamera* camera = renderer()->GetActiveCamera();
  const Eigen::Vector3d center((volume_[0] + volume_[1]) / 2, (volume_[2] + volume_[3]) / 2,
                               (volume_[4] + volume_[5]) / 2);
  const Eigen::Vector3d position = center - direction.normalized();
  camera->SetFocalPoint(center.data());
  camera->SetPosition(position.data());
  camera->SetViewUp(up.data());
  camera->SetViewAngle(30);
  frameBounds(volume_);
}

void SceneView::frameBounds(const std::array<double, 6>& bounds) {
  // vtkRenderer::ResetCamera fits the vertical extent only and crops the
  // box in narrow views; fit the bounding sphere in the narrower angle.
  vtkCamera* camera = renderer()->GetActiveCamera();
  const Eigen::Vector3d low(bounds[0], bounds[2], bounds[4]);
  const Eigen::Vector3d high(bounds[1], bounds[3], bounds[5]);
  const Eigen::Vector3d center = (low + high) / 2;
  const double radius = std::max(1e-9, (high - low).norm() / 2);
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
  const double vertical = camera->GetViewAngle() * kPi / 180;
  const double horizontal = 2 * std::atan(std::tan(vertical / 2) * aspect);
  const double half_angle = std::min(vertical, horizontal) / 2;
  const double distance = radius / std::sin(half_angle);
  Eigen::Vector3d direction;
  camera->GetDirectionOfProjection(direction.data());
  const Eigen::Vector3d position = center - distance * direction;
  camera->SetFocalPoint(center.data());
  camera->SetPosition(position.data());
  renderer()->ResetCameraClippingRange();
  framed_bounds_ = bounds;
  refit_on_resize_ = true;
  requestRender();
}

void SceneView::resizeEvent(QResizeEvent* event) {
  VtkViewWidget::resizeEvent(event);
  if (refit_on_resize_) frameBounds(framed_bounds_);
}

void SceneView::mousePressEvent(QMouseEvent* event) {
  refit_on_resize_ = false;
  VtkViewWidget::mousePressEvent(event);
}

void SceneView::wheelEvent(QWheelEvent* event) {
  refit_on_resize_ = false;
  VtkViewWidget::wheelEvent(event);
}

void SceneView::viewFrom(const Eigen::Vector3d& center, const Eigen::Vector3d& forward,
                         const Eigen::Vector3d& up, double view_angle_degrees) {
  vtkCamera* camera = renderer()->GetActiveCamera();
  const Eigen::Vector3d volume_center((volume_[0] + volume_[1]) / 2, (volume_[2] + volume_[3]) / 2,
                                      (volume_[4] + volume_[5]) / 2);
  // Focus at the volume's depth so rotating afterwards orbits the swarm.
  const double depth = std::max(1e-6, (volume_center - center).dot(forward.normalized()));
  const Eigen::Vector3d focal = center + depth * forward.normalized();
  camera->SetPosition(center.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  camera->SetViewAngle(view_angle_degrees);
  renderer()->ResetCameraClippingRange();
  refit_on_resize_ = false;
  requestRender();
}

}  // namespace swarmtrack
