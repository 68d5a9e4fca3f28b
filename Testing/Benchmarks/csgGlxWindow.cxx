// SPDX-License-Identifier: BSD-3-Clause
#include "csgGlxWindow.h"

#include <GL/glx.h>
#include <X11/Xlib.h>

namespace csg
{
struct GlxWindow::Handles
{
  Display* Connection = nullptr;
  Window Drawable = 0;
  Colormap Colours = 0;
  GLXContext Context = nullptr;
};

GlxWindow::~GlxWindow()
{
  if (!this->X)
  {
    return;
  }
  if (this->X->Context)
  {
    glXMakeCurrent(this->X->Connection, None, nullptr);
    glXDestroyContext(this->X->Connection, this->X->Context);
  }
  if (this->X->Drawable)
  {
    XDestroyWindow(this->X->Connection, this->X->Drawable);
    XFreeColormap(this->X->Connection, this->X->Colours);
  }
  XCloseDisplay(this->X->Connection);
  delete this->X;
}

bool GlxWindow::Create(int width, int height, std::string* error)
{
  Display* display = XOpenDisplay(nullptr);
  if (!display)
  {
    *error = "no X display (run under xvfb-run)";
    return false;
  }
  this->X = new Handles;
  this->X->Connection = display;
  const int attributes[] = { GLX_X_RENDERABLE, True, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
    GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
    GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, GLX_DOUBLEBUFFER, True, None };
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), attributes, &count);
  if (!configs || count == 0)
  {
    *error = "no GLX configuration with depth and stencil";
    return false;
  }
  const GLXFBConfig config = configs[0];
  XFree(configs);
  XVisualInfo* visual = glXGetVisualFromFBConfig(display, config);
  const Window root = RootWindow(display, visual->screen);
  XSetWindowAttributes windowAttributes{};
  this->X->Colours = XCreateColormap(display, root, visual->visual, AllocNone);
  windowAttributes.colormap = this->X->Colours;
  this->X->Drawable = XCreateWindow(display, root, 0, 0, width, height, 0, visual->depth,
    InputOutput, visual->visual, CWColormap, &windowAttributes);
  XFree(visual);
  XMapWindow(display, this->X->Drawable);
  // The legacy call gives the newest compatibility profile (4.5 on Mesa's llvmpipe).
  this->X->Context = glXCreateNewContext(display, config, GLX_RGBA_TYPE, nullptr, True);
  if (!this->X->Context || !glXMakeCurrent(display, this->X->Drawable, this->X->Context))
  {
    *error = "cannot make a GLX context current";
    return false;
  }
  return true;
}
}
