#pragma once

#include <QMainWindow>

class QUndoStack;

namespace swarmtrack {

class SceneView;

// The SwarmTrack workspace: the 3D view in the centre, docks around it.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  SceneView* sceneView() const { return scene_view_; }
  QUndoStack* undoStack() const { return undo_stack_; }

  // "SwarmTrack 0.1.0" plus the Qt, VTK and OpenCV versions in use.
  static QString versionReport();

 public slots:
  void showAbout();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void restoreSettings();
  void saveSettings() const;

  SceneView* scene_view_ = nullptr;
  QUndoStack* undo_stack_ = nullptr;
};

}  // namespace swarmtrack
