#pragma once

#include <QOpenGLWidget>
#include <QPoint>
#include <QTimer>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;
class vtkInteractorObserver;

namespace swarmtrack {

// Hosts VTK rendering in a QOpenGLWidget. Debian's VTK Qt module is Qt5-only,
// so this follows docs/qt6-vtk-widget.md: one vtkGenericOpenGLRenderWindow
// drawn into Qt's framebuffer, with a trackball camera and click picking.
class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  // Call once in main() before QApplication is constructed.
  static void SetUpDefaultSurfaceFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  void setInteractorStyle(vtkInteractorObserver* style);

  // Schedules one VTK render on the next paint. Cheap; batch freely.
  void requestRender();
  // True while the user moves the camera: a drag, or wheel steps in quick
  // succession.
  bool isInteracting() const { return interacting_; }
  // The frame time aimed at while the camera moves (0 = always draw at full
  // resolution). Software OpenGL pays per pixel, so the moving picture's
  // resolution adapts to reach it; stills are always drawn at full resolution.
  void setInteractiveFrameSeconds(double seconds);
  double interactiveFrameSeconds() const { return interactive_frame_seconds_; }
  // Resolution of the moving picture relative to the widget, in
  // [kMinimumInteractionRenderScale, 1]; kept from one interaction to the next.
  double interactionRenderScale() const { return interaction_render_scale_; }
  // How long the last moving frame took to draw (VTK render and blit), in s.
  double lastInteractiveFrameSeconds() const { return last_interactive_frame_seconds_; }
  // The part of the frame time the widget's own drawing may take; the rest
  // is left to Qt's composition of the window.
  double interactivePaintBudgetSeconds() const;

  static constexpr double kMinimumInteractionRenderScale = 0.25;

 signals:
  // A left click without a drag, in VTK display coordinates (pixels, y up,
  // device pixels) and in widget coordinates.
  void clicked(int display_x, int display_y, QPoint widget_position);
  // The user started or stopped moving the camera. After the stop a full
  // render is requested, so views may draw less while interacting.
  void interactionStarted();
  void interactionFinished();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  // The render window now has `scale` pixels per widget pixel (< 1 while the
  // camera moves): props sized in pixels rescale here to look the same.
  virtual void renderScaleChanged(double /*scale*/) {}

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;
  void hideEvent(QHideEvent* event) override;
  void changeEvent(QEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void cleanupGL();
  void setInteracting(bool interacting);
  // Back to the still picture when a drag's release will not arrive (focus
  // or the window lost, the view hidden).
  void endInteractionWithoutRelease();
  double renderScale() const;
  // Sizes the render window (and the interactor) for the current render scale.
  void applyRenderSize();
  // Moves the interaction render scale towards the paint budget, after a
  // moving frame that took `seconds`.
  void adaptInteractionRenderScale(double seconds);
  void setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0);
  static void OnRenderWindowEvent(vtkObject* caller, unsigned long event_id, void* client_data,
                                  void* call_data);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> render_window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  QMetaObject::Connection context_destroyed_connection_;
  unsigned long make_current_observer_ = 0;
  unsigned long is_current_observer_ = 0;
  unsigned long frame_observer_ = 0;
  unsigned long render_observer_ = 0;
  bool needs_render_ = true;
  bool in_paint_ = false;
  bool press_without_drag_ = false;
  bool interacting_ = false;
  QTimer wheel_timer_;  // ends a wheel interaction after a pause
  QPoint press_position_;
  QPointF last_event_position_;
  double interactive_frame_seconds_ = 1.0 / 30.0;
  double interaction_render_scale_ = 0.5;
  double last_interactive_frame_seconds_ = 0.0;
};

}  // namespace swarmtrack
