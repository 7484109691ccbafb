#include "widgets/scene/interactive_lod.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <vector>

namespace swarmtrack {
namespace {

// `lines` polylines of `length` points; point j of line i sits at (i, j, 0)
// and carries the value 1000 i + j in the array "value".
vtkSmartPointer<vtkPolyData> MakeLines(int lines, int length) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkFloatArray> values;
  values->SetName("value");
  for (int i = 0; i < lines; ++i) {
    std::vector<vtkIdType> ids;
    for (int j = 0; j < length; ++j) {
      ids.push_back(points->InsertNextPoint(i, j, 0));
      values->InsertNextValue(static_cast<float>(1000 * i + j));
    }
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  data->SetPoints(points);
  data->SetLines(cells);
  data->GetPointData()->AddArray(values);
  return data;
}

vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* data) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

// The "value" of every point of every line, line by line.
std::vector<std::vector<float>> LineValues(vtkPolyData* data) {
  std::vector<std::vector<float>> result;
  auto* values = vtkFloatArray::SafeDownCast(data->GetPointData()->GetArray("value"));
  auto cells = vtk::TakeSmartPointer(data->GetLines()->NewIterator());
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell()) {
    cells->GetCurrentCell(count, ids);
    std::vector<float> line;
    for (vtkIdType k = 0; k < count; ++k) line.push_back(values->GetValue(ids[k]));
    result.push_back(line);
  }
  return result;
}

TEST(DecimateLines, KeepsEveryKthPointAndBothEndsWithTheirData) {
  auto source = MakeLines(2, 25);
  vtkNew<vtkPolyData> target;
  DecimateLines(source, 10, target);
  const std::vector<std::vector<float>> expected{{0, 10, 20, 24}, {1000, 1010, 1020, 1024}};
  EXPECT_EQ(LineValues(target), expected);
  EXPECT_EQ(target->GetNumberOfPoints(), 8);
  double point[3];
  target->GetPoint(5, point);  // line 1, source point 10
  EXPECT_EQ(point[0], 1);
  EXPECT_EQ(point[1], 10);
}

TEST(DecimateLines, ShortLinesKeepTheirEnds) {
  auto source = MakeLines(1, 2);
  vtkNew<vtkPolyData> target;
  DecimateLines(source, 5, target);
  EXPECT_EQ(LineValues(target), (std::vector<std::vector<float>>{{0, 1}}));
}

TEST(InteractiveLod, DecimatesBigLineActorsWhileActiveAndRestoresThem) {
  vtkNew<vtkRenderer> renderer;
  auto big_data = MakeLines(20, 1000);  // 20000 points
  auto small_data = MakeLines(2, 50);   // below the size worth decimating
  auto big = MakeActor(big_data);
  auto small = MakeActor(small_data);
  renderer->AddActor(big);
  renderer->AddActor(small);
  vtkMapper* big_mapper = big->GetMapper();
  vtkMapper* small_mapper = small->GetMapper();
  big_mapper->ScalarVisibilityOff();

  InteractiveLod lod(renderer, 5000);
  lod.Begin();
  EXPECT_TRUE(lod.active());
  EXPECT_EQ(lod.stride(), 4);
  ASSERT_NE(big->GetMapper(), big_mapper);
  EXPECT_EQ(small->GetMapper(), small_mapper);
  auto* shown = vtkPolyData::SafeDownCast(big->GetMapper()->GetInput());
  ASSERT_NE(shown, nullptr);
  EXPECT_EQ(shown->GetNumberOfLines(), 20);
  EXPECT_EQ(shown->GetNumberOfPoints(), 20 * 251);  // 0, 4, ..., 996 and 999
  // The light mapper draws with the original's settings.
  EXPECT_FALSE(big->GetMapper()->GetScalarVisibility());

  lod.End();
  EXPECT_FALSE(lod.active());
  EXPECT_EQ(big->GetMapper(), big_mapper);
  EXPECT_EQ(small->GetMapper(), small_mapper);

  // Changed settings and data are picked up by the next interaction.
  big_mapper->ScalarVisibilityOn();
  auto longer = MakeLines(20, 2000);
  vtkPolyDataMapper::SafeDownCast(big_mapper)->SetInputData(longer);
  lod.Begin();
  EXPECT_TRUE(big->GetMapper()->GetScalarVisibility());
  shown = vtkPolyData::SafeDownCast(big->GetMapper()->GetInput());
  EXPECT_EQ(lod.stride(), 8);
  EXPECT_EQ(shown->GetNumberOfPoints(), 20 * 251);  // 0, 8, ..., 1992 and 1999
  lod.End();
  EXPECT_EQ(big->GetMapper(), big_mapper);

  // A new budget applies from the next interaction on.
  lod.setPointBudget(20000);
  EXPECT_EQ(lod.stride(), 8);
  lod.Begin();
  EXPECT_EQ(lod.stride(), 2);
  shown = vtkPolyData::SafeDownCast(big->GetMapper()->GetInput());
  EXPECT_EQ(shown->GetNumberOfPoints(), 20 * 1001);  // 0, 2, ..., 1998 and 1999
  lod.End();
}

TEST(InteractiveLod, LeavesScenesWithinTheBudgetAlone) {
  vtkNew<vtkRenderer> renderer;
  auto data = MakeLines(20, 1000);
  auto actor = MakeActor(data);
  renderer->AddActor(actor);
  vtkMapper* mapper = actor->GetMapper();
  InteractiveLod lod(renderer, 50000);
  lod.Begin();
  EXPECT_EQ(lod.stride(), 1);
  EXPECT_EQ(actor->GetMapper(), mapper);
  lod.End();
  EXPECT_EQ(actor->GetMapper(), mapper);
}

TEST(InteractiveLod, IgnoresHiddenActors) {
  vtkNew<vtkRenderer> renderer;
  auto data = MakeLines(20, 1000);
  auto actor = MakeActor(data);
  actor->VisibilityOff();
  renderer->AddActor(actor);
  vtkMapper* mapper = actor->GetMapper();
  InteractiveLod lod(renderer, 5000);
  lod.Begin();
  EXPECT_EQ(actor->GetMapper(), mapper);
  lod.End();
}

}  // namespace
}  // namespace swarmtrack
