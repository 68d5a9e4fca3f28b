// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgEglContext_h
#define csgEglContext_h

#include <string>

namespace csg
{
/**
 * A headless OpenGL 3.3 core context, current on this thread, with no surface (rendering
 * goes to framebuffer objects). Platforms, tried in this order for "auto": "device"
 * (EGL_EXT_platform_device: NVIDIA without X, Mesa's software device), "surfaceless"
 * (EGL_MESA_platform_surfaceless) and "default" (eglGetDisplay(EGL_DEFAULT_DISPLAY)).
 */
class EglContext
{
public:
  EglContext() = default;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  ~EglContext();

  /** False with *error saying why each platform failed. */
  bool Create(const std::string& platform, std::string* error);

  /** The platform that worked. */
  const std::string& GetPlatform() const { return this->Platform; }

private:
  bool CreateOn(void* display, std::string* error);

  void* Display = nullptr;
  void* Context = nullptr;
  std::string Platform;
};
}

#endif
