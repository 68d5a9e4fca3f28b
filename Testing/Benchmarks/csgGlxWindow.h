// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgGlxWindow_h
#define csgGlxWindow_h

#include <string>

namespace csg
{
/**
 * An X window with a GLX compatibility context, RGBA with 24-bit depth and 8-bit stencil,
 * current on this thread: what OpenCSG needs (its fixed-function passes and the stencil),
 * and enough for the GLSL traversal beside it. Needs a display (xvfb-run).
 */
class GlxWindow
{
public:
  GlxWindow() = default;
  GlxWindow(const GlxWindow&) = delete;
  GlxWindow& operator=(const GlxWindow&) = delete;
  ~GlxWindow();

  /** False with *error set when there is no display or no such configuration. */
  bool Create(int width, int height, std::string* error);

private:
  struct Handles;
  Handles* X = nullptr;
};
}

#endif
