#pragma once

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <algorithm>
#include <map>

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace swarmtrack {

// While the camera moves, draws a renderer's big polyline actors from a
// decimated copy of their data (every k-th point of each line, ends kept),
// so dragging a million-point scene stays fluid under software OpenGL,
// whose cost is per line segment, not per pixel. Still pictures always show
// the full data. Decimated copies are cached until their source changes.
class InteractiveLod {
 public:
  // Line points drawn per moving frame, over all decimated actors.
  static constexpr vtkIdType kDefaultPointBudget = 50000;
  // Actors with fewer line points than this are always drawn in full.
  static constexpr vtkIdType kMinimumDecimatedPoints = 10000;

  explicit InteractiveLod(vtkRenderer* renderer, vtkIdType point_budget = kDefaultPointBudget);
  ~InteractiveLod();

  // Swaps the mappers of visible line-only actors for decimated ones when
  // their points exceed the budget in total; a no-op when already active.
  void Begin();
  // Gives the actors their own mappers back.
  void End();
  bool active() const { return active_; }
  // Takes effect at the next Begin().
  void setPointBudget(vtkIdType budget) { point_budget_ = std::max<vtkIdType>(budget, 1); }
  vtkIdType pointBudget() const { return point_budget_; }
  // Every k-th point is kept while active (1 = no decimation).
  int stride() const { return stride_; }

 private:
  struct Entry {
    vtkSmartPointer<vtkActor> actor;  // held, so End() never sees a freed actor
    vtkSmartPointer<vtkPolyDataMapper> original;
    vtkSmartPointer<vtkPolyDataMapper> decimated;
    vtkSmartPointer<vtkPolyData> data;
    vtkMTimeType source_time = 0;  // source data MTime the copy was made from
    vtkMTimeType mapper_time = 0;  // original mapper MTime its settings came from
    int stride = 0;
  };

  vtkRenderer* renderer_;
  vtkIdType point_budget_;
  std::map<vtkActor*, Entry> entries_;
  bool active_ = false;
  int stride_ = 1;
};

// Copies every `stride`-th point of each line of `source` (first and last
// points always), with the point data, into `target`.
void DecimateLines(vtkPolyData* source, int stride, vtkPolyData* target);

}  // namespace swarmtrack
