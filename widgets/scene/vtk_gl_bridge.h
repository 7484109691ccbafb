#pragma once

// The raw OpenGL part of VtkViewWidget. It lives in its own file because
// VTK's GLEW header and Qt's OpenGL headers cannot share a translation unit.

class vtkGenericOpenGLRenderWindow;

namespace swarmtrack::vtk_gl {

// Resets VTK's cached GL state and sets its depth function (initializeGL).
void ResetState(vtkGenericOpenGLRenderWindow* window);
// Resets and pushes VTK's GL state before rendering (paintGL).
void BeginPaint(vtkGenericOpenGLRenderWindow* window);
// Blits VTK's display framebuffer into Qt's framebuffer object, then forces
// alpha to 1 (VTK's background alpha is 0).
void BlitToFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned int framebuffer,
                       int target_width, int target_height);
// Pops VTK's GL state (end of paintGL).
void EndPaint(vtkGenericOpenGLRenderWindow* window);

}  // namespace swarmtrack::vtk_gl
