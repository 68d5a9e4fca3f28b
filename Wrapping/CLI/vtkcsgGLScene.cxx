// SPDX-License-Identifier: BSD-3-Clause
#include "vtkcsgGLScene.h"

#include "vtkcsgCommands.h"
#include "vtkcsgMessages.h"
#include "vtkcsgSceneIO.h"

#include "vtkActor.h"
#include "vtkCSGTree.h"
#include "vtkCSGTreeOptimizer.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkOpenGLCSGMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

#include "csgScene.h"

#include <X11/Xlib.h>

#include <cmath>
#include <cstdlib>
#include <memory>

namespace vtkcsg
{
std::vector<double> ParseCamera(const std::string& text)
{
  std::vector<double> camera = ParseNumbers("--camera", text, 10, ',');
  if (!(camera[9] > 0 && camera[9] < 180))
  {
    throw UsageError("--camera: the view angle must lie in (0, 180) degrees");
  }
  return camera;
}

vtkSmartPointer<vtkCSGTree> ReadSceneForRendering(
  const std::string& path, bool optimize, MessageWindow* messages, nlohmann::json& stats)
{
  vtkSmartPointer<vtkCSGTree> tree = ReadScene(path, messages);
  stats["input"] = path;
  stats["primitives"] = static_cast<long long>(tree->GetNumberOfPrimitives());
  stats["optimized"] = optimize;
  if (optimize)
  {
    vtkNew<vtkCSGTreeOptimizer> optimizer;
    optimizer->SetInputData(tree);
    optimizer->Update();
    messages->ThrowIfError("optimize");
    tree = optimizer->GetOutput();
    stats["optimize_time_s"] = FieldValue(tree, "Seconds");
  }
  stats["nodes"] = static_cast<long long>(tree->GetNumberOfNodes());
  stats["tree_height"] = tree->GetHeight();
  return tree;
}

void RequireDisplay(const std::string& command, const std::string& hint)
{
  Display* display = XOpenDisplay(nullptr);
  if (!display)
  {
    const char* name = std::getenv("DISPLAY");
    throw Error(command + " needs an X display for OpenGL, and " +
      (name && *name ? "DISPLAY '" + std::string(name) + "' cannot be opened"
                     : std::string("DISPLAY is not set")) +
      ": " + hint);
  }
  // Kept open: an X server resets when its last client leaves, and a window made during the
  // reset (VTK's, next) finds no GLX and aborts.
  static const std::unique_ptr<Display, int (*)(Display*)> keep(display, XCloseDisplay);
}

GLScene::GLScene(vtkCSGTree* tree, int width, int height, bool offScreen)
{
  this->Window->SetSize(width, height);
  this->Window->SetMultiSamples(0); // one ray per pixel, as the CPU reference
  this->Window->SetOffScreenRendering(offScreen ? 1 : 0);
  this->Window->AddRenderer(this->Renderer);
  this->Mapper->SetInputData(tree);
  this->Actor->SetMapper(this->Mapper);
  this->Renderer->AddActor(this->Actor);
  this->Renderer->SetBackground(0, 0, 0);
}

GLScene::~GLScene() = default;

void GLScene::PlaceCamera(const std::vector<double>& camera, vtkCSGTree* tree)
{
  // Framed as the CPU reference frames it.
  csg::Box box;
  const bool framed = csg::FramingBounds(tree->GetScene(), box);
  double bounds[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = box.lo[axis];
    bounds[2 * axis + 1] = box.hi[axis];
  }

  vtkCamera* active = this->Renderer->GetActiveCamera();
  if (!camera.empty())
  {
    active->SetPosition(camera.data());
    active->SetFocalPoint(camera.data() + 3);
    active->SetViewUp(camera.data() + 6);
    active->SetViewAngle(camera[9]);
    active->OrthogonalizeViewUp();
    if (framed)
    {
      this->Renderer->ResetCameraClippingRange(bounds);
    }
  }
  else if (framed)
  {
    this->Renderer->ResetCamera(bounds); // and the clipping range
  }
}

std::string GLScene::RendererString()
{
  this->Window->MakeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " (" + (version ? version : "?") + ")";
}
}
