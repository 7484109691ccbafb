#include "widgets/scene/interactive_lod.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <vector>

namespace swarmtrack {
namespace {

// The polyline-only input of a plain polydata mapper, or nullptr.
vtkPolyData* LineInput(vtkActor* actor) {
  if (!actor->GetVisibility()) return nullptr;
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  // Subclasses (point gaussian, glyphs) draw something else than lines.
  if (!mapper || !mapper->IsA("vtkOpenGLPolyDataMapper") ||
      mapper->IsA("vtkOpenGLPointGaussianMapper")) {
    return nullptr;
  }
  auto* data = vtkPolyData::SafeDownCast(mapper->GetInput());
  if (!data || data->GetNumberOfLines() == 0 || data->GetNumberOfPolys() != 0 ||
      data->GetNumberOfStrips() != 0 || data->GetNumberOfVerts() != 0) {
    return nullptr;
  }
  return data->GetNumberOfPoints() >= InteractiveLod::kMinimumDecimatedPoints ? data : nullptr;
}

}  // namespace

void DecimateLines(vtkPolyData* source, int stride, vtkPolyData* target) {
  vtkNew<vtkPoints> points;
  points->SetDataType(source->GetPoints()->GetDataType());
  vtkNew<vtkCellArray> lines;
  target->Initialize();
  target->GetPointData()->CopyAllocate(source->GetPointData(),
                                       source->GetNumberOfPoints() / stride + 1);
  std::vector<vtkIdType> kept;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  auto cells = vtk::TakeSmartPointer(source->GetLines()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell()) {
    cells->GetCurrentCell(count, ids);
    kept.clear();
    for (vtkIdType i = 0; i < count; ++i) {
      if (i % stride != 0 && i != count - 1) continue;
      const vtkIdType id = points->InsertNextPoint(source->GetPoint(ids[i]));
      target->GetPointData()->CopyData(source->GetPointData(), ids[i], id);
      kept.push_back(id);
    }
    lines->InsertNextCell(static_cast<vtkIdType>(kept.size()), kept.data());
  }
  target->SetPoints(points);
  target->SetLines(lines);
}

InteractiveLod::InteractiveLod(vtkRenderer* renderer, vtkIdType point_budget)
    : renderer_(renderer), point_budget_(std::max<vtkIdType>(point_budget, 1)) {}

InteractiveLod::~InteractiveLod() { End(); }

void InteractiveLod::Begin() {
  if (active_) return;
  std::vector<std::pair<vtkActor*, vtkPolyData*>> candidates;
  vtkIdType total = 0;
  vtkActorCollection* actors = renderer_->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) {
    if (vtkPolyData* data = LineInput(actor)) {
      candidates.emplace_back(actor, data);
      total += data->GetNumberOfPoints();
    }
  }
  // Forget actors that left the renderer.
  for (auto it = entries_.begin(); it != entries_.end();) {
    bool present = false;
    for (const auto& candidate : candidates) present |= candidate.first == it->first;
    it = present ? std::next(it) : entries_.erase(it);
  }
  stride_ = 1;
  if (total <= point_budget_) return;
  stride_ = static_cast<int>((total + point_budget_ - 1) / point_budget_);
  for (const auto& [actor, data] : candidates) {
    Entry& entry = entries_[actor];
    entry.actor = actor;
    auto* original = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    if (!entry.decimated) {
      entry.decimated = vtkSmartPointer<vtkPolyDataMapper>::New();
      entry.data = vtkSmartPointer<vtkPolyData>::New();
    }
    if (entry.original != original || entry.source_time != data->GetMTime() ||
        entry.stride != stride_) {
      DecimateLines(data, stride_, entry.data);
      entry.source_time = data->GetMTime();
      entry.stride = stride_;
    }
    // Colours, lookup table and scalar mode follow the original's settings.
    if (entry.original != original || entry.mapper_time != original->GetMTime()) {
      entry.decimated->ShallowCopy(original);
      entry.decimated->SetInputData(entry.data);
      entry.original = original;
      entry.mapper_time = original->GetMTime();
    }
    actor->SetMapper(entry.decimated);
  }
  active_ = true;
}

void InteractiveLod::End() {
  if (!active_) return;
  for (auto& item : entries_) {
    Entry& entry = item.second;
    if (entry.actor->GetMapper() == entry.decimated) entry.actor->SetMapper(entry.original);
  }
  active_ = false;
}

}  // namespace swarmtrack
