// SPDX-License-Identifier: BSD-3-Clause
// What `render --backend gl` and `view` share: the command-line camera and size, the scene
// read and optimized, and a VTK window that draws it with vtkOpenGLCSGMapper.
#ifndef vtkcsgGLScene_h
#define vtkcsgGLScene_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

class vtkActor;
class vtkCSGTree;
class vtkOpenGLCSGMapper;
class vtkRenderWindow;
class vtkRenderer;

namespace vtkcsg
{
class MessageWindow;

/** `--camera px,py,pz,fx,fy,fz,ux,uy,uz,angle`; a UsageError for a bad count or angle. */
std::vector<double> ParseCamera(const std::string& text);

/** Reads the scene and, when asked, optimizes it; records both steps in stats. */
vtkSmartPointer<vtkCSGTree> ReadSceneForRendering(
  const std::string& path, bool optimize, MessageWindow* messages, nlohmann::json& stats);

/**
 * Throws an Error naming `command` and ending with `hint` unless an X display can be
 * opened: VTK's X window aborts the process without one. Once only per process.
 */
void RequireDisplay(const std::string& command, const std::string& hint);

/** A window of one renderer and one actor drawing the tree, no multisampling. */
struct GLScene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkOpenGLCSGMapper> Mapper;
  vtkNew<vtkActor> Actor;

  GLScene(vtkCSGTree* tree, int width, int height, bool offScreen);
  ~GLScene();

  /**
   * The camera as vtkCSGReferenceRenderer places it: `camera` (10 numbers, see
   * ParseCamera) or, when empty, the tree framed as vtkRenderer::ResetCamera from VTK's
   * default camera, halfspaces' infinite sides replaced by the finite primitives' bounds.
   * The clipping range then covers the whole tree.
   */
  void PlaceCamera(const std::vector<double>& camera, vtkCSGTree* tree);

  /** "GL_RENDERER (GL_VERSION)" of the window's context, once it has rendered. */
  std::string RendererString();
};
}

#endif
