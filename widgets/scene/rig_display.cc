#include "widgets/scene/rig_display.h"

#include "widgets/document/document.h"
#include "widgets/scene/scene_view.h"

#include <Eigen/LU>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>

namespace swarmtrack {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Ray direction in world coordinates through an ideal pixel.
Eigen::Vector3d RayThrough(const Camera& camera, double u, double v) {
  const Eigen::Vector3d in_camera = camera.K.inverse() * Eigen::Vector3d(u, v, 1);
  return camera.R.transpose() * in_camera;
}

}  // namespace

RigDisplay::RigDisplay(Document* document, SceneView* view, QObject* parent)
    : QObject(parent), document_(document), view_(view) {
  const double colors[2][3] = {{0.35, 0.75, 1.0}, {1.0, 0.55, 0.3}};
  for (int i = 0; i < 2; ++i) {
    actors_[i] = vtkSmartPointer<vtkActor>::New();
    actors_[i]->GetProperty()->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    actors_[i]->GetProperty()->SetLineWidth(1.0);
    actors_[i]->GetProperty()->LightingOff();
    actors_[i]->PickableOff();
    actors_[i]->VisibilityOff();
    view_->renderer()->AddActor(actors_[i]);
  }
  connect(document_, &Document::rigChanged, this, &RigDisplay::rebuild);
  connect(document_, &Document::tracksChanged, this, &RigDisplay::rebuild);
  rebuild();
}

RigDisplay::~RigDisplay() {
  for (auto& actor : actors_) view_->renderer()->RemoveActor(actor);
}

bool RigDisplay::hasCameras() const { return document_->rig() && document_->rig()->HasMetric(); }

void RigDisplay::rebuild() {
  const StereoRig* rig = document_->rig();
  for (int i = 0; i < 2; ++i) {
    if (!rig || !rig->HasMetric()) {
      actors_[i]->VisibilityOff();
      continue;
    }
    const Camera& camera = rig->camera(i);
    const std::array<double, 6> volume = view_->volume();
    const Eigen::Vector3d center((volume[0] + volume[1]) / 2, (volume[2] + volume[3]) / 2,
                                 (volume[4] + volume[5]) / 2);
    const Eigen::Vector3d c = camera.Center();
    // Deep enough to see which way it looks, short of the volume.
    const double depth = 0.3 * std::max(1e-6, (center - c).norm());
    const double w = camera.width - 0.5, h = camera.height - 0.5;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(c.data());
    for (const auto& corner : {std::array<double, 2>{-0.5, -0.5}, {w, -0.5}, {w, h}, {-0.5, h}}) {
      const Eigen::Vector3d ray = RayThrough(camera, corner[0], corner[1]);
      // Scale so the far rectangle sits at `depth` along the optical axis.
      const Eigen::Vector3d p = c + depth * ray / (camera.R.row(2).dot(ray));
      points->InsertNextPoint(p.data());
    }
    // The image's top edge gets a small triangle, so "up" is visible.
    const Eigen::Vector3d top_left(points->GetPoint(1)), top_right(points->GetPoint(2));
    const Eigen::Vector3d up = -camera.R.row(1).transpose();
    const Eigen::Vector3d apex =
        (top_left + top_right) / 2 + up * 0.15 * (top_right - top_left).norm();
    points->InsertNextPoint(apex.data());
    vtkNew<vtkCellArray> lines;
    for (vtkIdType k = 1; k <= 4; ++k) {
      const vtkIdType ray[2] = {0, k};
      lines->InsertNextCell(2, ray);
    }
    const vtkIdType rim[5] = {1, 2, 3, 4, 1};
    lines->InsertNextCell(5, rim);
    const vtkIdType hat[3] = {1, 5, 2};
    lines->InsertNextCell(3, hat);
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    actors_[i]->SetMapper(mapper);
    actors_[i]->VisibilityOn();
  }
  view_->requestRender();
}

void RigDisplay::viewFromCamera(View which) {
  const StereoRig* rig = document_->rig();
  if (!rig || !rig->HasMetric()) return;
  const Camera& camera = CameraOf(*rig, which);
  const Eigen::Vector3d forward = camera.R.row(2).transpose();
  const Eigen::Vector3d up = -camera.R.row(1).transpose();
  const double fov = 2 * std::atan(camera.height / (2 * camera.K(1, 1))) * 180 / kPi;
  view_->viewFrom(camera.Center(), forward, up, fov);
}

}  // namespace swarmtrack
