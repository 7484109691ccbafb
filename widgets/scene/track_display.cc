#include "widgets/scene/track_display.h"

#include "widgets/document/document.h"
#include "widgets/document/track_style.h"
#include "widgets/scene/scene_view.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

constexpr const char* kColorArray = "color";
constexpr const char* kSpeedArray = "speed";

// Each sphere is one splat shaded as a sphere lit by the headlight (ambient
// plus Lambert diffuse with the normal's view-z), the picture the triangle
// mesh of a sphere glyph gave at a fraction of the triangles.
constexpr const char* kSphereSplatShader =
    "//VTK::Color::Impl\n"
    "float r2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (r2 > 1.0) discard;\n"
    "diffuseColor *= sqrt(1.0 - r2);\n";

// A verified point's ring: the outer band of a splat larger than the sphere.
constexpr const char* kRingSplatShader =
    "//VTK::Color::Impl\n"
    "float r2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (r2 > 1.0 || r2 < 0.5) discard;\n";
// The ring's radius in sphere radii, and the unselected lines' opacity while dimmed.
constexpr double kRingScale = 2.0;
constexpr double kDimmedOpacity = 0.12;

// Speed at point i in world units per frame: from the previous point, or to
// the next one for the first point; 0 when neither has a position.
double PointSpeed(const Track& track, size_t i) {
  const auto speed = [&](size_t a, size_t b) {
    const TrackPoint& p = track.points[a];
    const TrackPoint& q = track.points[b];
    if (!p.HasPosition() || !q.HasPosition()) return -1.0;
    return (q.position - p.position).norm() / std::max(1, q.frame - p.frame);
  };
  if (i > 0) {
    const double s = speed(i - 1, i);
    if (s >= 0) return s;
  }
  if (i + 1 < track.points.size()) {
    const double s = speed(i, i + 1);
    if (s >= 0) return s;
  }
  return 0;
}

void SetUpColorArrays(vtkPolyData* data) {
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName(kColorArray);
  colors->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> speeds;
  speeds->SetName(kSpeedArray);
  data->GetPointData()->AddArray(colors);
  data->GetPointData()->AddArray(speeds);
}

void AppendPoint(vtkPolyData* data, const Eigen::Vector3d& position, const QColor& color,
                 double speed) {
  data->GetPoints()->InsertNextPoint(position.data());
  const unsigned char rgb[3] = {static_cast<unsigned char>(color.red()),
                                static_cast<unsigned char>(color.green()),
                                static_cast<unsigned char>(color.blue())};
  vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetArray(kColorArray))
      ->InsertNextTypedTuple(rgb);
  vtkFloatArray::SafeDownCast(data->GetPointData()->GetArray(kSpeedArray))
      ->InsertNextValue(static_cast<float>(speed));
}

// Bounds start empty (min > max) and grow to hold each point.
void ExtendBounds(const Eigen::Vector3d& position, std::array<double, 6>* bounds) {
  auto& b = *bounds;
  for (int axis = 0; axis < 3; ++axis) {
    const double v = position[axis];
    if (b[2 * axis] > b[2 * axis + 1]) {
      b[2 * axis] = b[2 * axis + 1] = v;
    } else {
      b[2 * axis] = std::min(b[2 * axis], v);
      b[2 * axis + 1] = std::max(b[2 * axis + 1], v);
    }
  }
}

int ChunkOf(TrackId id) {
  return static_cast<int>(((id % TrackDisplay::kLineChunks) + TrackDisplay::kLineChunks) %
                          TrackDisplay::kLineChunks);
}

void ResetPolyData(vtkPolyData* data) {
  data->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  data->SetPoints(points);
  SetUpColorArrays(data);
}

}  // namespace

TrackDisplay::TrackDisplay(Document* document, SceneView* view, QObject* parent)
    : QObject(parent), document_(document), view_(view) {
  speed_lut_ = vtkSmartPointer<vtkLookupTable>::New();
  speed_lut_->SetHueRange(0.667, 0.0);
  speed_lut_->SetSaturationRange(0.85, 0.85);
  speed_lut_->SetValueRange(1.0, 1.0);
  speed_lut_->SetNumberOfTableValues(256);
  speed_lut_->Build();

  auto make_actor = [](vtkPolyData* data, vtkLookupTable* lut) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetLookupTable(lut);
    mapper->SetScalarModeToUsePointFieldData();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
  };

  for (LineChunk& chunk : chunks_) {
    chunk.lines = vtkSmartPointer<vtkPolyData>::New();
    ResetPolyData(chunk.lines);
    chunk.actor = make_actor(chunk.lines, speed_lut_);
    chunk.actor->GetProperty()->SetLineWidth(1.0);
    chunk.actor->GetProperty()->LightingOff();
  }

  selected_lines_ = vtkSmartPointer<vtkPolyData>::New();
  ResetPolyData(selected_lines_);
  selected_actor_ = make_actor(selected_lines_, speed_lut_);
  selected_actor_->GetMapper()->ScalarVisibilityOff();
  const QColor highlight = SelectionColor();
  selected_actor_->GetProperty()->SetColor(highlight.redF(), highlight.greenF(), highlight.blueF());
  selected_actor_->GetProperty()->SetLineWidth(3.5);
  selected_actor_->GetProperty()->LightingOff();

  sphere_centers_ = vtkSmartPointer<vtkPolyData>::New();
  ResetPolyData(sphere_centers_);
  sphere_mapper_ = vtkSmartPointer<vtkPointGaussianMapper>::New();
  sphere_mapper_->SetInputData(sphere_centers_);
  sphere_mapper_->SetLookupTable(speed_lut_);
  sphere_mapper_->SetScalarModeToUsePointFieldData();
  sphere_mapper_->EmissiveOff();
  sphere_mapper_->SetSplatShaderCode(kSphereSplatShader);
  sphere_mapper_->SetTriangleScale(1.0f);  // the splat is the unit disc
  spheres_actor_ = vtkSmartPointer<vtkActor>::New();
  spheres_actor_->SetMapper(sphere_mapper_);
  spheres_actor_->GetProperty()->SetAmbient(0.3);
  spheres_actor_->GetProperty()->SetDiffuse(0.8);

  verified_centers_ = vtkSmartPointer<vtkPolyData>::New();
  ResetPolyData(verified_centers_);
  verified_mapper_ = vtkSmartPointer<vtkPointGaussianMapper>::New();
  verified_mapper_->SetInputData(verified_centers_);
  verified_mapper_->ScalarVisibilityOff();
  verified_mapper_->EmissiveOff();
  verified_mapper_->SetSplatShaderCode(kRingSplatShader);
  verified_mapper_->SetTriangleScale(1.0f);
  verified_actor_ = vtkSmartPointer<vtkActor>::New();
  verified_actor_->SetMapper(verified_mapper_);
  const QColor verified = VerifiedColor();
  verified_actor_->GetProperty()->SetColor(verified.redF(), verified.greenF(), verified.blueF());
  verified_actor_->GetProperty()->SetAmbient(1.0);
  verified_actor_->GetProperty()->SetDiffuse(0.0);
  verified_actor_->PickableOff();

  scalar_bar_ = vtkSmartPointer<vtkScalarBarActor>::New();
  scalar_bar_->SetLookupTable(speed_lut_);
  scalar_bar_->SetNumberOfLabels(5);
  scalar_bar_->SetMaximumWidthInPixels(90);
  scalar_bar_->SetMaximumHeightInPixels(300);
  scalar_bar_->SetPosition(0.84, 0.08);
  scalar_bar_->SetWidth(0.14);
  scalar_bar_->SetHeight(0.5);
  scalar_bar_->UnconstrainedFontSizeOn();
  scalar_bar_->GetTitleTextProperty()->SetFontSize(13);
  scalar_bar_->GetTitleTextProperty()->ItalicOff();
  scalar_bar_->GetTitleTextProperty()->ShadowOff();
  scalar_bar_->GetLabelTextProperty()->SetFontSize(11);
  scalar_bar_->GetLabelTextProperty()->ItalicOff();
  scalar_bar_->GetLabelTextProperty()->ShadowOff();
  scalar_bar_->SetLabelFormat("%.3g");
  scalar_bar_->PickableOff();
  scalar_bar_->VisibilityOff();

  vtkRenderer* renderer = view_->renderer();
  for (LineChunk& chunk : chunks_) renderer->AddActor(chunk.actor);
  renderer->AddActor(selected_actor_);
  renderer->AddActor(spheres_actor_);
  renderer->AddActor(verified_actor_);
  renderer->AddActor2D(scalar_bar_);

  connect(document_, &Document::tracksChanged, this, &TrackDisplay::onTracksChanged);
  connect(document_, &Document::tracksEdited, this, &TrackDisplay::onTracksEdited);
  connect(document_, &Document::selectionChanged, this, [this] {
    rebuildSelection();
    rebuildSpheres();
    applyDimming();
    view_->requestRender();
  });
  connect(document_, &Document::currentFrameChanged, this, &TrackDisplay::onFrameChanged);
  connect(document_, &Document::focusRequested, this, &TrackDisplay::focusOn);
  connect(view_, &VtkViewWidget::clicked, this, [this](int x, int y, QPoint) { onClicked(x, y); });
  applyColorMode();
  onTracksChanged();
}

TrackDisplay::~TrackDisplay() {
  vtkRenderer* renderer = view_->renderer();
  for (LineChunk& chunk : chunks_) renderer->RemoveActor(chunk.actor);
  renderer->RemoveActor(selected_actor_);
  renderer->RemoveActor(spheres_actor_);
  renderer->RemoveActor(verified_actor_);
  renderer->RemoveActor2D(scalar_bar_);
}

void TrackDisplay::setColorMode(ColorMode mode) {
  if (mode == color_mode_) return;
  color_mode_ = mode;
  applyColorMode();
  view_->requestRender();
}

void TrackDisplay::applyColorMode() {
  const bool by_speed = color_mode_ == ColorMode::kBySpeed;
  std::vector<vtkActor*> actors{spheres_actor_.Get()};
  for (LineChunk& chunk : chunks_) actors.push_back(chunk.actor);
  for (vtkActor* actor : actors) {
    vtkMapper* mapper = actor->GetMapper();
    mapper->SelectColorArray(by_speed ? kSpeedArray : kColorArray);
    if (by_speed) {
      mapper->SetColorModeToMapScalars();
      mapper->SetScalarRange(0, max_speed_);
      mapper->UseLookupTableScalarRangeOff();
    } else {
      mapper->SetColorModeToDirectScalars();
    }
  }
  speed_lut_->SetTableRange(0, max_speed_);
  const QString units = view_->units().isEmpty() ? tr("units") : view_->units();
  scalar_bar_->SetTitle(tr("Speed\n(%1/frame)").arg(units).toUtf8().constData());
  scalar_bar_->SetVisibility(by_speed);
}

void TrackDisplay::setDimUnselected(bool dim) {
  if (dim == dim_unselected_) return;
  dim_unselected_ = dim;
  applyDimming();
  view_->requestRender();
}

void TrackDisplay::applyDimming() {
  const bool dimmed = dim_unselected_ && !document_->selection().isEmpty();
  for (LineChunk& chunk : chunks_) {
    chunk.actor->GetProperty()->SetOpacity(dimmed ? kDimmedOpacity : 1.0);
  }
}

void TrackDisplay::setTimeWindow(int half_width) {
  half_width = std::max(0, half_width);
  if (half_width == time_window_) return;
  time_window_ = half_width;
  rebuildLines();
  rebuildSelection();
  view_->requestRender();
}

bool TrackDisplay::inWindow(FrameIndex frame) const {
  return time_window_ == 0 || std::abs(frame - document_->currentFrame()) <= time_window_;
}

void TrackDisplay::buildLines(const std::vector<const Track*>& tracks, vtkPolyData* data,
                              std::vector<TrackId>* cell_tracks) const {
  ResetPolyData(data);
  cell_tracks->clear();
  vtkNew<vtkCellArray> cells;
  std::vector<vtkIdType> ids;
  for (const Track* track : tracks) {
    const QColor color = TrackColor(track->id);
    auto flush = [&] {
      if (ids.size() >= 2) {
        cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
        cell_tracks->push_back(track->id);
      }
      ids.clear();
    };
    // Frame gaps are bridged (the object is the same); a point without a 3D
    // position breaks the line.
    for (size_t i = 0; i < track->points.size(); ++i) {
      const TrackPoint& point = track->points[i];
      if (!inWindow(point.frame)) continue;
      if (!point.HasPosition()) {
        flush();
        continue;
      }
      ids.push_back(data->GetNumberOfPoints());
      AppendPoint(data, point.position, color, PointSpeed(*track, i));
    }
    flush();
  }
  data->SetLines(cells);
  data->Modified();
}

void TrackDisplay::rebuildLines() {
  std::array<std::vector<const Track*>, kLineChunks> tracks;
  for (const Track& track : document_->tracks().tracks()) {
    tracks[ChunkOf(track.id)].push_back(&track);
  }
  for (int c = 0; c < kLineChunks; ++c) {
    buildLines(tracks[c], chunks_[c].lines, &chunks_[c].cell_tracks);
  }
}

void TrackDisplay::rebuildChunk(int chunk) {
  std::vector<const Track*> tracks;
  for (const Track& track : document_->tracks().tracks()) {
    if (ChunkOf(track.id) == chunk) tracks.push_back(&track);
  }
  buildLines(tracks, chunks_[chunk].lines, &chunks_[chunk].cell_tracks);
}

void TrackDisplay::rebuildSelection() {
  std::vector<const Track*> tracks;
  for (TrackId id : document_->selection()) {
    if (const Track* track = document_->tracks().Find(id)) tracks.push_back(track);
  }
  std::sort(tracks.begin(), tracks.end(),
            [](const Track* a, const Track* b) { return a->id < b->id; });
  buildLines(tracks, selected_lines_, &selected_line_tracks_);
}

void TrackDisplay::rebuildSpheres() {
  ResetPolyData(sphere_centers_);
  ResetPolyData(verified_centers_);
  sphere_tracks_.clear();
  const FrameIndex frame = document_->currentFrame();
  for (const Track& track : document_->tracks().tracks()) {
    const TrackPoint* point = track.At(frame);
    if (!point || !point->HasPosition()) continue;
    const size_t index = static_cast<size_t>(point - track.points.data());
    const QColor color = document_->isSelected(track.id) ? SelectionColor() : TrackColor(track.id);
    AppendPoint(sphere_centers_, point->position, color, PointSpeed(track, index));
    sphere_tracks_.push_back(track.id);
    if (point->HasFlag(kFlagVerified)) {
      AppendPoint(verified_centers_, point->position, VerifiedColor(), 0);
    }
  }
  for (vtkPolyData* centers : {sphere_centers_.Get(), verified_centers_.Get()}) {
    vtkNew<vtkCellArray> vertices;
    for (vtkIdType i = 0; i < centers->GetNumberOfPoints(); ++i) vertices->InsertNextCell(1, &i);
    centers->SetVerts(vertices);
    centers->Modified();
  }
}

void TrackDisplay::onTracksChanged() {
  // Bounds, sphere size and the speed range follow the data.
  std::array<double, 6> bounds{1, -1, 1, -1, 1, -1};
  std::vector<double> speeds;
  for (const Track& track : document_->tracks().tracks()) {
    for (size_t i = 0; i < track.points.size(); ++i) {
      const TrackPoint& point = track.points[i];
      if (!point.HasPosition()) continue;
      ExtendBounds(point.position, &bounds);
      speeds.push_back(PointSpeed(track, i));
    }
  }
  track_bounds_ = bounds;
  if (!speeds.empty()) {
    // The 99th percentile, so a few outliers do not wash out the colours.
    const size_t k = std::min(speeds.size() - 1, speeds.size() * 99 / 100);
    std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
    max_speed_ = std::max(1e-12, speeds[k]);
  } else {
    max_speed_ = 1;
  }
  const std::array<double, 6> volume = bounds[0] <= bounds[1] ? bounds : view_->volume();
  const double diagonal =
      std::sqrt(std::pow(volume[1] - volume[0], 2) + std::pow(volume[3] - volume[2], 2) +
                std::pow(volume[5] - volume[4], 2));
  sphere_radius_ = std::max(1e-9, 0.004 * diagonal);
  sphere_mapper_->SetScaleFactor(sphere_radius_);
  verified_mapper_->SetScaleFactor(kRingScale * sphere_radius_);
  applyColorMode();
  rebuildLines();
  rebuildSelection();
  rebuildSpheres();
  view_->requestRender();
}

void TrackDisplay::onTracksEdited(const QSet<TrackId>& ids) {
  // Bounds only grow here, and the speed colour range stays: both are
  // whole-set figures that a single edit hardly moves.
  std::array<bool, kLineChunks> dirty{};
  for (TrackId id : ids) {
    dirty[ChunkOf(id)] = true;
    const Track* track = document_->tracks().Find(id);
    if (!track) continue;
    for (const TrackPoint& point : track->points) {
      if (point.HasPosition()) ExtendBounds(point.position, &track_bounds_);
    }
  }
  for (int c = 0; c < kLineChunks; ++c) {
    if (dirty[c]) rebuildChunk(c);
  }
  rebuildSelection();
  rebuildSpheres();
  view_->requestRender();
}

void TrackDisplay::onFrameChanged() {
  if (time_window_ > 0) {
    rebuildLines();
    rebuildSelection();
  }
  rebuildSpheres();
  view_->requestRender();
}

TrackId TrackDisplay::pick(int display_x, int display_y) const {
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.005);
  picker->PickFromListOn();
  picker->AddPickList(spheres_actor_);
  picker->AddPickList(selected_actor_);
  for (const LineChunk& chunk : chunks_) picker->AddPickList(chunk.actor);
  if (!picker->Pick(display_x, display_y, 0, view_->renderer())) return -1;
  const vtkIdType cell = picker->GetCellId();
  if (cell < 0) return -1;
  vtkActor* actor = picker->GetActor();
  for (const LineChunk& chunk : chunks_) {
    if (actor == chunk.actor && cell < static_cast<vtkIdType>(chunk.cell_tracks.size())) {
      return chunk.cell_tracks[cell];
    }
  }
  if (actor == selected_actor_ && cell < static_cast<vtkIdType>(selected_line_tracks_.size())) {
    return selected_line_tracks_[cell];
  }
  // A splat's cell is the vertex of its centre.
  if (actor == spheres_actor_ && cell < static_cast<vtkIdType>(sphere_tracks_.size())) {
    return sphere_tracks_[cell];
  }
  return -1;
}

void TrackDisplay::onClicked(int display_x, int display_y) {
  const TrackId id = pick(display_x, display_y);
  document_->setSelection(id >= 0 ? QSet<TrackId>{id} : QSet<TrackId>{});
}

void TrackDisplay::focusOn(const QSet<TrackId>& ids) {
  std::array<double, 6> bounds{1, -1, 1, -1, 1, -1};
  for (TrackId id : ids) {
    const Track* track = document_->tracks().Find(id);
    if (!track) continue;
    for (const TrackPoint& point : track->points) {
      if (!point.HasPosition()) continue;
      ExtendBounds(point.position, &bounds);
    }
  }
  if (bounds[0] > bounds[1]) return;
  // Pad so a straight or short track does not fill the picture edge to edge.
  const double pad = 4 * sphere_radius_;
  for (int axis = 0; axis < 3; ++axis) {
    bounds[2 * axis] -= pad;
    bounds[2 * axis + 1] += pad;
  }
  view_->frameBounds(bounds);
}

int TrackDisplay::lineCount() const {
  size_t count = 0;
  for (const LineChunk& chunk : chunks_) count += chunk.cell_tracks.size();
  return static_cast<int>(count);
}
double TrackDisplay::unselectedOpacity() const {
  return chunks_[0].actor->GetProperty()->GetOpacity();
}

int TrackDisplay::verifiedMarkerCount() const {
  return static_cast<int>(verified_centers_->GetNumberOfPoints());
}

int TrackDisplay::sphereCount() const { return static_cast<int>(sphere_tracks_.size()); }
int TrackDisplay::selectedLineCount() const {
  return static_cast<int>(selected_line_tracks_.size());
}

}  // namespace swarmtrack
