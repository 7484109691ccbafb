#pragma once

#include "core/tracks/track_set.h"

#include <QObject>
#include <QSet>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkActor;
class vtkLookupTable;
class vtkPointGaussianMapper;
class vtkPolyData;
class vtkScalarBarActor;

namespace swarmtrack {

class Document;
class SceneView;

// Draws the Document's tracks in a SceneView (a Slicer-style display
// adapter): every track as a polyline in one vtkPolyData, the current
// frame's positions as spheres (ringed when verified), the selection
// highlighted with the other tracks dimmed, and cell picking
// that selects a track. Rebuilds only what a change touches and asks for one
// render per change: the lines live in kLineChunks polydata (track id modulo
// kLineChunks), so an edit of one track rebuilds one chunk, not a million
// points.
class TrackDisplay : public QObject {
  Q_OBJECT

 public:
  enum class ColorMode { kById, kBySpeed };
  static constexpr int kLineChunks = 32;

  TrackDisplay(Document* document, SceneView* view, QObject* parent = nullptr);
  ~TrackDisplay() override;

  ColorMode colorMode() const { return color_mode_; }
  void setColorMode(ColorMode mode);
  // 0 shows whole tracks; n > 0 shows frames within +-n of the current one.
  int timeWindow() const { return time_window_; }
  void setTimeWindow(int half_width);

  // While tracks are selected, the others are drawn faint so the selection
  // stands out among hundreds of lines (on by default).
  bool dimUnselected() const { return dim_unselected_; }
  void setDimUnselected(bool dim);

  // The track drawn at a display position (VTK pixels, y up), or -1.
  TrackId pick(int display_x, int display_y) const;

  // For tests and benchmarks: number of polylines and of spheres drawn.
  int lineCount() const;
  int sphereCount() const;
  int selectedLineCount() const;
  // Opacity of the unselected tracks' lines: 1, or less while dimmed.
  double unselectedOpacity() const;
  // Rings around this frame's verified points.
  int verifiedMarkerCount() const;
  // Bounds of all track positions, or an empty box when there are none.
  std::array<double, 6> trackBounds() const { return track_bounds_; }

 private:
  void rebuildLines();
  void rebuildSelection();
  void rebuildSpheres();
  void onFrameChanged();
  void onTracksChanged();
  void onTracksEdited(const QSet<TrackId>& ids);
  void rebuildChunk(int chunk);
  void onClicked(int display_x, int display_y);
  void focusOn(const QSet<TrackId>& ids);
  void applyColorMode();
  void applyDimming();
  // Fills `data` with polylines of the given tracks inside the time window.
  void buildLines(const std::vector<const Track*>& tracks, vtkPolyData* data,
                  std::vector<TrackId>* cell_tracks) const;
  bool inWindow(FrameIndex frame) const;

  Document* document_;
  SceneView* view_;
  ColorMode color_mode_ = ColorMode::kById;
  int time_window_ = 0;
  bool dim_unselected_ = true;
  double sphere_radius_ = 0.01;
  double max_speed_ = 1;
  std::array<double, 6> track_bounds_{1, -1, 1, -1, 1, -1};

  struct LineChunk {
    vtkSmartPointer<vtkPolyData> lines;
    vtkSmartPointer<vtkActor> actor;
    std::vector<TrackId> cell_tracks;  // track id per polyline cell
  };
  std::array<LineChunk, kLineChunks> chunks_;
  vtkSmartPointer<vtkPolyData> selected_lines_;
  vtkSmartPointer<vtkActor> selected_actor_;
  std::vector<TrackId> selected_line_tracks_;
  vtkSmartPointer<vtkPolyData> sphere_centers_;
  vtkSmartPointer<vtkPointGaussianMapper> sphere_mapper_;
  vtkSmartPointer<vtkActor> spheres_actor_;
  std::vector<TrackId> sphere_tracks_;             // track id per sphere centre
  vtkSmartPointer<vtkPolyData> verified_centers_;  // this frame's verified points
  vtkSmartPointer<vtkPointGaussianMapper> verified_mapper_;
  vtkSmartPointer<vtkActor> verified_actor_;
  vtkSmartPointer<vtkLookupTable> speed_lut_;
  vtkSmartPointer<vtkScalarBarActor> scalar_bar_;
};

}  // namespace swarmtrack
