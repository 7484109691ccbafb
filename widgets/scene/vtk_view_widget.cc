#include "widgets/scene/vtk_view_widget.h"

#include "widgets/scene/vtk_gl_bridge.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

// The trackball style without the keys that would quit, toggle stereo or
// need timers we do not run.
bool IsIgnoredVtkKey(int key) {
  switch (key) {
    case Qt::Key_E:
    case Qt::Key_Q:
    case Qt::Key_3:
    case Qt::Key_J:
    case Qt::Key_T:
    case Qt::Key_F:
      return true;
    default:
      return false;
  }
}

const char* KeySym(int key) {
  switch (key) {
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_Return:
      return "Return";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Space:
      return "space";
    case Qt::Key_Plus:
      return "plus";
    case Qt::Key_Minus:
      return "minus";
    default:
      return nullptr;
  }
}

}  // namespace

void VtkViewWidget::SetUpDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
  // Without sharing, floating a dock destroys and recreates the GL context.
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
}

VtkViewWidget::VtkViewWidget(QWidget* parent) : QOpenGLWidget(parent) {
  render_window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  render_window_->SetReadyForRendering(false);
  render_window_->SetFrameBlitModeToNoBlit();
  // VTK's default of 8 samples more than halves the frame rate on llvmpipe.
  render_window_->SetMultiSamples(0);
  render_window_->SetForceMaximumHardwareLineWidth(1);

  auto add_observer = [this](unsigned long event) {
    vtkNew<vtkCallbackCommand> command;
    command->SetClientData(this);
    command->SetCallback(&VtkViewWidget::OnRenderWindowEvent);
    return render_window_->AddObserver(event, command);
  };
  make_current_observer_ = add_observer(vtkCommand::WindowMakeCurrentEvent);
  is_current_observer_ = add_observer(vtkCommand::WindowIsCurrentEvent);
  frame_observer_ = add_observer(vtkCommand::WindowFrameEvent);

  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  render_window_->AddRenderer(renderer_);

  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(render_window_);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  interactor_->EnableRenderOff();
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetClientData(this);
    command->SetCallback(&VtkViewWidget::OnRenderWindowEvent);
    render_observer_ = interactor_->AddObserver(vtkCommand::RenderEvent, command);
  }
  interactor_->Initialize();

  wheel_timer_.setSingleShot(true);
  wheel_timer_.setInterval(300);
  connect(&wheel_timer_, &QTimer::timeout, this, [this] {
    // A button held elsewhere (not a drag in this view) does not keep the
    // wheel's interaction going.
    if (QApplication::mouseButtons() == Qt::NoButton || QWidget::mouseGrabber() != this) {
      setInteracting(false);
    }
  });

  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(160, 120);
}

VtkViewWidget::~VtkViewWidget() {
  // Disconnect first: the signal would otherwise fire into a half-destroyed object.
  QObject::disconnect(context_destroyed_connection_);
  if (context()) {
    makeCurrent();
    cleanupGL();
    doneCurrent();
  }
  interactor_->RemoveObserver(render_observer_);
  render_window_->RemoveObserver(make_current_observer_);
  render_window_->RemoveObserver(is_current_observer_);
  render_window_->RemoveObserver(frame_observer_);
}

vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return render_window_; }
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return interactor_; }

void VtkViewWidget::setInteractorStyle(vtkInteractorObserver* style) {
  interactor_->SetInteractorStyle(style);
}

void VtkViewWidget::requestRender() {
  needs_render_ = true;
  update();
}

void VtkViewWidget::setInteractiveFrameSeconds(double seconds) {
  interactive_frame_seconds_ = std::max(0.0, seconds);
  if (interacting_) applyRenderSize();
}

double VtkViewWidget::interactivePaintBudgetSeconds() const {
  return 0.7 * interactive_frame_seconds_;
}

double VtkViewWidget::renderScale() const {
  const bool reduced = interacting_ && interactive_frame_seconds_ > 0;
  return devicePixelRatioF() * (reduced ? interaction_render_scale_ : 1.0);
}

void VtkViewWidget::adaptInteractionRenderScale(double seconds) {
  last_interactive_frame_seconds_ = seconds;
  if (interactive_frame_seconds_ <= 0 || seconds <= 0) return;
  // The cost is mostly per pixel, that is, with the square of the scale.
  const double wanted =
      interaction_render_scale_ * std::sqrt(interactivePaintBudgetSeconds() / seconds);
  const double scale = std::clamp(wanted, kMinimumInteractionRenderScale, 1.0);
  // Small changes are not worth a new framebuffer size.
  if (std::abs(scale - interaction_render_scale_) > 0.1 * interaction_render_scale_ ||
      scale == 1.0 || scale == kMinimumInteractionRenderScale) {
    interaction_render_scale_ = scale;
  }
}

void VtkViewWidget::applyRenderSize() {
  const double scale = renderScale();
  const int render_width = std::max(1, static_cast<int>(std::lround(width() * scale)));
  const int render_height = std::max(1, static_cast<int>(std::lround(height() * scale)));
  const int* size = render_window_->GetSize();
  if (size[0] == render_width && size[1] == render_height) return;
  interactor_->UpdateSize(render_width, render_height);
  render_window_->SetSize(render_width, render_height);
  // Text is sized in points: scaling the DPI keeps labels the same size on screen.
  // Relative to the still picture, which keeps VTK's DPI of 72.
  const double relative_scale = scale / devicePixelRatioF();
  render_window_->SetDPI(std::max(1, static_cast<int>(std::lround(72 * relative_scale))));
  renderScaleChanged(relative_scale);
  // Restate the last pointer position in the new pixels, so the next move
  // turns the camera by the pointer's motion only.
  setEventPosition(last_event_position_, QApplication::keyboardModifiers());
  interactor_->SetLastEventPosition(interactor_->GetEventPosition());
  needs_render_ = true;
}

void VtkViewWidget::setInteracting(bool interacting) {
  if (interacting == interacting_) return;
  interacting_ = interacting;
  applyRenderSize();
  if (interacting) {
    emit interactionStarted();
  } else {
    emit interactionFinished();
    requestRender();
  }
}

void VtkViewWidget::OnRenderWindowEvent(vtkObject*, unsigned long event_id, void* client_data,
                                        void* call_data) {
  auto* self = static_cast<VtkViewWidget*>(client_data);
  switch (event_id) {
    case vtkCommand::WindowMakeCurrentEvent: {
      // Never QOpenGLWidget::makeCurrent() here: it rebinds Qt's framebuffer
      // and VTK then attaches its buffers to it, leaving a black picture.
      QOpenGLContext* context = self->context();
      if (context && QOpenGLContext::currentContext() != context) {
        context->makeCurrent(context->surface());
      }
      break;
    }
    case vtkCommand::WindowIsCurrentEvent: {
      auto* is_current = static_cast<bool*>(call_data);
      *is_current = self->context() && QOpenGLContext::currentContext() == self->context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      if (!self->in_paint_) self->update();
      break;
    case vtkCommand::RenderEvent:
      self->needs_render_ = true;
      self->update();
      break;
    default:
      break;
  }
}

void VtkViewWidget::initializeGL() {
  vtk_gl::ResetState(render_window_);
  render_window_->SetReadyForRendering(true);
  render_window_->SetOwnContext(0);
  render_window_->OpenGLInitContext();
  needs_render_ = true;

  QObject::disconnect(context_destroyed_connection_);
  context_destroyed_connection_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                                          &VtkViewWidget::cleanupGL, Qt::DirectConnection);
}

void VtkViewWidget::cleanupGL() {
  if (!render_window_->GetReadyForRendering()) return;
  makeCurrent();
  render_window_->Finalize();
  render_window_->SetReadyForRendering(false);
}

void VtkViewWidget::resizeGL(int, int) {
  applyRenderSize();
  needs_render_ = true;
}

void VtkViewWidget::paintGL() {
  if (!render_window_->GetReadyForRendering()) return;
  in_paint_ = true;
  vtk_gl::BeginPaint(render_window_);
  QElapsedTimer paint_timer;
  paint_timer.start();
  const bool moving_frame = needs_render_ && interacting_;
  if (needs_render_) {
    render_window_->Render();
    needs_render_ = false;
  }
  makeCurrent();  // Safe here: VTK is done.
  const qreal dpr = devicePixelRatioF();
  // Rounded as the render size is, so that a still is copied 1:1.
  vtk_gl::BlitToFramebuffer(render_window_, defaultFramebufferObject(),
                            static_cast<int>(std::lround(width() * dpr)),
                            static_cast<int>(std::lround(height() * dpr)));
  if (moving_frame) {
    // Software OpenGL draws in other threads: wait for them to time the frame.
    // Qt's composition would wait for the same work a moment later.
    render_window_->WaitForCompletion();
    adaptInteractionRenderScale(paint_timer.nsecsElapsed() * 1e-9);
  }
  vtk_gl::EndPaint(render_window_);
  in_paint_ = false;
}

void VtkViewWidget::setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers,
                                     int repeat) {
  last_event_position_ = position;
  const double scale = renderScale();
  // VTK's y axis points up.
  const int x = static_cast<int>(position.x() * scale);
  const int y = static_cast<int>((height() - position.y()) * scale - 1);
  interactor_->SetEventInformation(x, y, (modifiers & Qt::ControlModifier) ? 1 : 0,
                                   (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
  // A press ends a wheel interaction first, so a click picks at full resolution.
  if (event->buttons() == event->button()) {
    wheel_timer_.stop();
    setInteracting(false);
  }
  setEventPosition(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton:
      press_without_drag_ = true;
      press_position_ = event->position().toPoint();
      interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, event);
      break;
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent, event);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent, event);
      break;
    default:
      break;
  }
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (event->buttons() == Qt::NoButton) {
    wheel_timer_.stop();
    setInteracting(false);
  }
  setEventPosition(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton: {
      interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, event);
      if (press_without_drag_) {
        const int* position = interactor_->GetEventPosition();
        emit clicked(position[0], position[1], event->position().toPoint());
      }
      press_without_drag_ = false;
      break;
    }
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent, event);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent, event);
      break;
    default:
      break;
  }
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) {
  if (press_without_drag_ && (event->position().toPoint() - press_position_).manhattanLength() >
                                 QApplication::startDragDistance()) {
    press_without_drag_ = false;
  }
  // Before VTK moves the camera, so the moving frame is already the light one.
  if (event->buttons() != Qt::NoButton) setInteracting(true);
  if (interacting_) applyRenderSize();  // the scale adapted to the last frame
  setEventPosition(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, event);
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers(), 1);
  if (event->button() == Qt::LeftButton) {
    interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, event);
  }
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  setInteracting(true);
  applyRenderSize();  // the scale adapted to the last frame
  wheel_timer_.start();
  setEventPosition(event->position(), event->modifiers());
  if (event->angleDelta().y() > 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  } else if (event->angleDelta().y() < 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  }
  event->accept();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* event) {
  if (IsIgnoredVtkKey(event->key())) {
    QOpenGLWidget::keyPressEvent(event);
    return;
  }
  const QByteArray text = event->text().toLatin1();
  const char key_code = text.isEmpty() ? 0 : text[0];
  const Qt::KeyboardModifiers modifiers = event->modifiers();
  interactor_->SetKeyEventInformation((modifiers & Qt::ControlModifier) ? 1 : 0,
                                      (modifiers & Qt::ShiftModifier) ? 1 : 0, key_code,
                                      event->count(), KeySym(event->key()));
  interactor_->InvokeEvent(vtkCommand::KeyPressEvent, event);
  if (key_code) interactor_->InvokeEvent(vtkCommand::CharEvent, event);
  // Let the window see keys VTK does not use (shortcuts, frame stepping).
  event->ignore();
}

void VtkViewWidget::keyReleaseEvent(QKeyEvent* event) {
  const QByteArray text = event->text().toLatin1();
  const char key_code = text.isEmpty() ? 0 : text[0];
  interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, key_code,
                                      event->count(), KeySym(event->key()));
  interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, event);
  event->ignore();
}

void VtkViewWidget::endInteractionWithoutRelease() {
  wheel_timer_.stop();
  setInteracting(false);
}

void VtkViewWidget::focusOutEvent(QFocusEvent* event) {
  // A popup or dialog that takes the pointer mid-drag swallows the release.
  if (QApplication::mouseButtons() == Qt::NoButton || QWidget::mouseGrabber() != this) {
    endInteractionWithoutRelease();
  }
  QOpenGLWidget::focusOutEvent(event);
}

void VtkViewWidget::hideEvent(QHideEvent* event) {
  endInteractionWithoutRelease();
  QOpenGLWidget::hideEvent(event);
}

void VtkViewWidget::changeEvent(QEvent* event) {
  if (event->type() == QEvent::ActivationChange && !isActiveWindow()) {
    endInteractionWithoutRelease();
  }
  QOpenGLWidget::changeEvent(event);
}

void VtkViewWidget::enterEvent(QEnterEvent* event) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
  QOpenGLWidget::enterEvent(event);
}

void VtkViewWidget::leaveEvent(QEvent* event) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
  QOpenGLWidget::leaveEvent(event);
}

}  // namespace swarmtrack
