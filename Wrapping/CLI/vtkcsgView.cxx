// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg view`: a scene in an interactive window, drawn by vtkOpenGLCSGMapper.
#include "vtkcsgCommands.h"
#include "vtkcsgGLScene.h"
#include "vtkcsgMessages.h"

#include "vtkCSGTree.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <iostream>

namespace vtkcsg
{
namespace
{
struct ViewArguments
{
  std::string Input, Screenshot;
  int Width = 960, Height = 540;
  std::vector<double> Camera;
  bool Optimize = true;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg view SCENE [options]\n"
        "\n"
        "Opens a window on a CSG scene (.csg.json, OpenSCAD .csg or .scad), ray traced per pixel\n"
        "by vtkOpenGLCSGMapper: drag to rotate (trackball camera), right-drag or wheel to\n"
        "zoom, middle-drag to pan, 'r' to reset the camera, 'q' to quit.\n"
        "\n"
        "  --size WxH              window size in pixels (default 960x540)\n"
        "  --camera px,py,pz,fx,fy,fz,ux,uy,uz,angle\n"
        "                          the initial camera, as for render; default: framed\n"
        "  --no-optimize           draw the tree as read, without vtkCSGTreeOptimizer\n"
        "  --screenshot OUT.png    draw once in the window, write it and exit (scripts, tests)\n"
        "  -h, --help              this text\n";
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], ViewArguments& args)
{
  const bool parsed =
    CommandLine("view")
      .AddOption({ "--size" },
        [&](
          const std::string&, const std::string& v) { ParseImageSize(v, args.Width, args.Height); })
      .AddOption({ "--camera" },
        [&](const std::string&, const std::string& v) { args.Camera = ParseCamera(v); })
      .AddFlag({ "--no-optimize" }, [&] { args.Optimize = false; })
      .AddOption(
        { "--screenshot" }, [&](const std::string&, const std::string& v) { args.Screenshot = v; })
      .OnWord(CommandLine::One(args.Input, "SCENE"))
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Input.empty())
  {
    throw UsageError("give a SCENE (see vtkcsg view --help)");
  }
  return true;
}

/** Writes the window (client data) as the screenshot and ends the event loop. */
struct Screenshot
{
  vtkRenderWindowInteractor* Interactor;
  std::string Path;
  bool Written = false;

  static void OnTimer(vtkObject*, unsigned long, void* self, void*)
  {
    auto* shot = static_cast<Screenshot*>(self);
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(shot->Interactor->GetRenderWindow());
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    png->SetFileName(shot->Path.c_str());
    png->Write();
    shot->Written = png->GetErrorCode() == 0;
    shot->Interactor->TerminateApp();
  }
};
}

int RunView(int argc, char* argv[])
{
  ViewArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();
  nlohmann::json stats;
  vtkSmartPointer<vtkCSGTree> tree =
    ReadSceneForRendering(args.Input, args.Optimize, messages, stats);
  RequireDisplay("view", "run it where there is a screen (or under xvfb-run)");
  GLScene gl(tree, args.Width, args.Height, false);
  gl.Window->SetWindowName(("vtkcsg view " + args.Input).c_str());
  gl.PlaceCamera(args.Camera, tree);

  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(gl.Window);
  interactor->Initialize();
  Screenshot shot{ interactor, args.Screenshot };
  vtkNew<vtkCallbackCommand> onTimer;
  if (!args.Screenshot.empty())
  {
    onTimer->SetCallback(Screenshot::OnTimer);
    onTimer->SetClientData(&shot);
    interactor->AddObserver(vtkCommand::TimerEvent, onTimer);
    interactor->CreateOneShotTimer(1); // fires once the loop runs, after the first render
  }
  gl.Window->Render();
  messages->ThrowIfError("render");
  std::cout << stats["primitives"] << " primitives, tree height " << stats["tree_height"] << ", "
            << gl.RendererString() << std::endl;
  interactor->Start();
  messages->ThrowIfError("render");
  if (!args.Screenshot.empty())
  {
    if (!shot.Written)
    {
      messages->ThrowIfError("'" + args.Screenshot + "'");
      throw Error("'" + args.Screenshot + "': cannot write the screenshot");
    }
    std::cout << "wrote " << args.Screenshot << std::endl;
  }
  return 0;
}
}
