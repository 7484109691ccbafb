#include "widgets/scene/vtk_gl_bridge.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

namespace swarmtrack::vtk_gl {

void ResetState(vtkGenericOpenGLRenderWindow* window) {
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->vtkglDepthFunc(GL_LEQUAL);
}

void BeginPaint(vtkGenericOpenGLRenderWindow* window) {
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
}

void BlitToFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned int framebuffer,
                       int target_width, int target_height) {
  vtkOpenGLState* state = window->GetState();
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, buffers);
  glDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);

  const int* size = window->GetSize();
  window->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, target_width, target_height,
                                 GL_COLOR_BUFFER_BIT, GL_LINEAR);

  GLboolean mask[4];
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  GLfloat clear[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(mask[0], mask[1], mask[2], mask[3]);
  glClearColor(clear[0], clear[1], clear[2], clear[3]);
}

void EndPaint(vtkGenericOpenGLRenderWindow* window) { window->GetState()->Pop(); }

}  // namespace swarmtrack::vtk_gl
