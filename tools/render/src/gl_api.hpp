// The few legacy OpenGL 1.x entry points the overlay uses, loaded through the context's own
// GetProcAddress. Calling through this table (instead of linking gl* symbols) keeps the drawing
// code independent of which GL library the final binary links first (a known pitfall: GLVND's
// libGL before OSMesa makes glGetString return NULL).
#pragma once

#include <GL/gl.h>

namespace dynobs::render::detail {

// clang-format off
#define DYNOBS_GL_FUNCTIONS(X) \
  X(glGetString) X(glGetError) X(glGetIntegerv) X(glFinish) X(glViewport) X(glScissor) \
  X(glEnable) X(glDisable) X(glClear) X(glClearColor) X(glMatrixMode) X(glLoadIdentity) \
  X(glLoadMatrixd) X(glPushMatrix) X(glPopMatrix) X(glPushAttrib) X(glPopAttrib) X(glPointSize) \
  X(glLineWidth) X(glDepthRange) X(glDepthMask) X(glDepthFunc) X(glBlendFunc) X(glColor3ub) \
  X(glColor4ub) X(glBegin) X(glEnd) X(glVertex3f) X(glVertex2f) X(glEnableClientState) \
  X(glDisableClientState) X(glVertexPointer) X(glColorPointer) X(glDrawArrays) X(glReadPixels) \
  X(glPixelStorei) X(glDrawPixels) X(glRasterPos2i) X(glPixelZoom) X(glReadBuffer)
// clang-format on

/// Function table; each member has the exact type of the GL function of the same name.
struct GlApi {
#define DYNOBS_GL_MEMBER(name) decltype(&::name) name = nullptr;
  DYNOBS_GL_FUNCTIONS(DYNOBS_GL_MEMBER)
#undef DYNOBS_GL_MEMBER
};

/// A context's GetProcAddress (OSMesaGetProcAddress, glfwGetProcAddress, ...).
using GetProcAddress = void* (*)(const char*);

/// Loads every entry through `loader`; throws std::runtime_error naming the first one missing.
GlApi load_gl_api(GetProcAddress loader);

}  // namespace dynobs::render::detail
