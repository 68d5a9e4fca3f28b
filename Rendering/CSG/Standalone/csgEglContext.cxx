// SPDX-License-Identifier: BSD-3-Clause
#include "csgEglContext.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vector>

namespace csg
{
namespace
{
template <typename Function>
Function Extension(const char* name)
{
  return reinterpret_cast<Function>(eglGetProcAddress(name));
}
}

EglContext::~EglContext()
{
  if (this->Display)
  {
    eglMakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (this->Context)
    {
      eglDestroyContext(this->Display, this->Context);
    }
    eglTerminate(this->Display);
  }
}

bool EglContext::CreateOn(void* display, std::string* error)
{
  EGLint major = 0, minor = 0;
  if (!display || !eglInitialize(display, &major, &minor))
  {
    *error += " (no display)";
    return false;
  }
  // The default surface type is a window, which headless displays do not offer.
  const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint configs = 0;
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  EGLContext context = EGL_NO_CONTEXT;
  if (eglBindAPI(EGL_OPENGL_API) &&
    eglChooseConfig(display, configAttributes, &config, 1, &configs) && configs > 0)
  {
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  }
  // Without a surface: needs EGL_KHR_surfaceless_context, which Mesa and NVIDIA have.
  if (context == EGL_NO_CONTEXT ||
    !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
  {
    *error += configs == 0 ? std::string(" (no OpenGL configuration)")
                           : " (no OpenGL 3.3 core context without a surface, EGL error " +
        std::to_string(eglGetError()) + ")";
    if (context != EGL_NO_CONTEXT)
    {
      eglDestroyContext(display, context);
    }
    eglTerminate(display);
    return false;
  }
  this->Display = display;
  this->Context = context;
  return true;
}

bool EglContext::Create(const std::string& platform, std::string* error)
{
  auto getPlatformDisplay = Extension<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  auto queryDevices = Extension<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  error->clear();
  if (platform == "auto" || platform == "device")
  {
    *error += "device:";
    EGLint count = 0;
    std::vector<EGLDeviceEXT> devices(16);
    if (getPlatformDisplay && queryDevices &&
      queryDevices(static_cast<EGLint>(devices.size()), devices.data(), &count))
    {
      for (EGLint i = 0; i < count; ++i)
      {
        if (this->CreateOn(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), error))
        {
          this->Platform = "device " + std::to_string(i) + " of " + std::to_string(count);
          return true;
        }
      }
    }
    *error += " (" + std::to_string(count) + " devices); ";
  }
  if (platform == "auto" || platform == "surfaceless")
  {
    *error += "surfaceless:";
    if (getPlatformDisplay &&
      this->CreateOn(
        getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), error))
    {
      this->Platform = "surfaceless";
      return true;
    }
    *error += "; ";
  }
  if (platform == "auto" || platform == "default")
  {
    *error += "default:";
    if (this->CreateOn(eglGetDisplay(EGL_DEFAULT_DISPLAY), error))
    {
      this->Platform = "default";
      return true;
    }
  }
  if (platform != "auto" && platform != "device" && platform != "surfaceless" &&
    platform != "default")
  {
    *error = "unknown platform '" + platform + "' (auto, device, surfaceless, default)";
  }
  return false;
}
}
