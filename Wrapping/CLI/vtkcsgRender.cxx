// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg render`: ray traces a scene into a PNG, optionally with its buffers as .vti, on
// the CPU (vtkCSGReferenceRenderer) or in OpenGL (vtkOpenGLCSGMapper, vtkCSGIdBuffer).
#include "vtkcsgCommands.h"
#include "vtkcsgGLScene.h"
#include "vtkcsgMessages.h"
#include "vtkcsgSceneIO.h"

#include "vtkCSGIdBuffer.h"
#include "vtkCSGReferenceRenderer.h"
#include "vtkCSGTree.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLCSGMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataWriter.h"

#include <chrono>
#include <iomanip>
#include <iostream>

namespace vtkcsg
{
namespace
{
struct RenderArguments
{
  std::string Input, Output, Buffers, Stats;
  std::string Backend = "gl";
  int Width = 1280, Height = 720;
  int Frames = 1;             // timed frames of the gl backend, on a camera orbit
  std::vector<double> Camera; // px, py, pz, fx, fy, fz, ux, uy, uz, angle; empty: framed
  bool Optimize = true;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg render SCENE -o IMAGE.png [options]\n"
        "\n"
        "Ray traces a CSG scene (.csg.json, OpenSCAD .csg or .scad), one ray per pixel,\n"
        "with the single-hit traversal. Prints the figures.\n"
        "\n"
        "  -o, --output IMAGE.png  the shaded image\n"
        "  --backend gl|cpu        gl (default): the GLSL traversal of vtkOpenGLCSGMapper in\n"
        "                          an off-screen window (needs an X display: xvfb-run);\n"
        "                          cpu: the C++ reference traversal, threaded\n"
        "  --size WxH              image size in pixels (default 1280x720)\n"
        "  --frames N              gl: time N frames (default 1) on a 20 degree orbit\n"
        "                          about the focal point after the image; ms_per_frame\n"
        "                          is their mean (the first frame, which builds the\n"
        "                          shader, is ms_first_frame)\n"
        "  --camera px,py,pz,fx,fy,fz,ux,uy,uz,angle\n"
        "                          position, focal point, view up and vertical view angle\n"
        "                          in degrees, as vtkCamera; default: the scene framed as\n"
        "                          vtkRenderer::ResetCamera does, looking down -z\n"
        "  --no-optimize           trace the tree as read, without vtkCSGTreeOptimizer\n"
        "  --buffers OUT.vti       write the buffers as VTK image data: PrimitiveId, FaceId,\n"
        "                          Depth (distance from the camera) and RGB; cpu adds\n"
        "                          Normal and Steps\n"
        "  --stats FILE.json       write the figures as JSON\n"
        "  -h, --help              this text\n";
}

bool HasExtension(const std::string& path, const std::string& extension)
{
  return path.size() > extension.size() &&
    path.compare(path.size() - extension.size(), extension.size(), extension) == 0;
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], RenderArguments& args)
{
  const bool parsed =
    CommandLine("render")
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption(
        { "--backend" }, [&](const std::string&, const std::string& v) { args.Backend = v; })
      .AddOption({ "--size" },
        [&](
          const std::string&, const std::string& v) { ParseImageSize(v, args.Width, args.Height); })
      .AddOption({ "--frames" },
        [&](const std::string& o, const std::string& v) {
          args.Frames = static_cast<int>(ParseInteger(o, v, 1));
        })
      .AddOption({ "--camera" },
        [&](const std::string&, const std::string& v) { args.Camera = ParseCamera(v); })
      .AddFlag({ "--no-optimize" }, [&] { args.Optimize = false; })
      .AddOption(
        { "--buffers" }, [&](const std::string&, const std::string& v) { args.Buffers = v; })
      .AddOption({ "--stats" }, [&](const std::string&, const std::string& v) { args.Stats = v; })
      .OnWord(CommandLine::One(args.Input, "SCENE"))
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Input.empty())
  {
    throw UsageError("give a SCENE (see vtkcsg render --help)");
  }
  if (args.Backend != "cpu" && args.Backend != "gl")
  {
    throw UsageError("unknown backend '" + args.Backend + "' (available: gl, cpu)");
  }
  if (args.Frames != 1 && args.Backend != "gl")
  {
    throw UsageError("--frames times the gl backend only");
  }
  if (!HasExtension(args.Output, ".png"))
  {
    throw UsageError(args.Output.empty() ? "-o IMAGE.png is required"
                                         : "'" + args.Output + "': the image is written as .png");
  }
  if (!args.Buffers.empty() && !HasExtension(args.Buffers, ".vti"))
  {
    throw UsageError("'" + args.Buffers + "': the buffers are written as .vti");
  }
  return true;
}

std::vector<double> FieldTuple(vtkImageData* image, const char* name)
{
  vtkDataArray* array = image->GetFieldData()->GetArray(name);
  std::vector<double> values(array ? array->GetNumberOfComponents() : 0);
  for (size_t k = 0; k < values.size(); ++k)
  {
    values[k] = array->GetComponent(0, static_cast<int>(k));
  }
  return values;
}

vtkSmartPointer<vtkImageData> RenderCPU(
  const RenderArguments& args, vtkCSGTree* tree, MessageWindow* messages, nlohmann::json& stats)
{
  vtkNew<vtkCSGReferenceRenderer> renderer;
  renderer->SetInputData(tree);
  renderer->SetWidth(args.Width);
  renderer->SetHeight(args.Height);
  if (!args.Camera.empty())
  {
    renderer->ResetCameraOff();
    renderer->SetPosition(args.Camera.data());
    renderer->SetFocalPoint(args.Camera.data() + 3);
    renderer->SetViewUp(args.Camera.data() + 6);
    renderer->SetViewAngle(args.Camera[9]);
  }
  renderer->Update();
  messages->ThrowIfError("render");
  vtkImageData* image = renderer->GetOutput();
  stats["ms_per_frame"] = FieldTuple(image, "Milliseconds")[0];
  stats["mean_steps_per_pixel"] = FieldTuple(image, "MeanStepsPerPixel")[0];
  stats["camera"] = { { "position", FieldTuple(image, "CameraPosition") },
    { "focal_point", FieldTuple(image, "CameraFocalPoint") },
    { "view_up", FieldTuple(image, "CameraViewUp") },
    { "view_angle", FieldTuple(image, "CameraViewAngle")[0] } };
  return image;
}

/** One frame, finished on the GPU, in milliseconds. */
double TimeFrame(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  window->WaitForCompletion();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

vtkSmartPointer<vtkImageData> RenderGL(
  const RenderArguments& args, vtkCSGTree* tree, MessageWindow* messages, nlohmann::json& stats)
{
  RequireDisplay("render --backend gl", "run it under xvfb-run, or use --backend cpu");
  GLScene gl(tree, args.Width, args.Height, true);
  gl.PlaceCamera(args.Camera, tree);
  vtkCamera* camera = gl.Renderer->GetActiveCamera();
  stats["camera"] = { { "position",
                        std::vector<double>(camera->GetPosition(), camera->GetPosition() + 3) },
    { "focal_point", std::vector<double>(camera->GetFocalPoint(), camera->GetFocalPoint() + 3) },
    { "view_up", std::vector<double>(camera->GetViewUp(), camera->GetViewUp() + 3) },
    { "view_angle", camera->GetViewAngle() } };
  stats["ms_first_frame"] = TimeFrame(gl.Window);
  messages->ThrowIfError("render");
  stats["gl_renderer"] = gl.RendererString();

  vtkNew<vtkWindowToImageFilter> colours;
  colours->SetInput(gl.Window);
  colours->SetInputBufferTypeToRGB();
  colours->ReadFrontBufferOff();
  colours->ShouldRerenderOff();
  colours->Update();
  vtkNew<vtkCSGIdBuffer> ids;
  if (!ids->Capture(gl.Renderer))
  {
    messages->ThrowIfError("id buffer");
    throw Error("the id buffer could not be captured");
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(ids->GetIdBuffer());
  vtkDataArray* rgb = colours->GetOutput()->GetPointData()->GetScalars();
  rgb->SetName("RGB");
  image->GetPointData()->AddArray(rgb);
  image->GetPointData()->SetActiveScalars("RGB");

  // The orbit: 20 degrees in all about the view up through the focal point.
  double total = 0;
  for (int frame = 0; frame < args.Frames; ++frame)
  {
    camera->Azimuth(20.0 / args.Frames);
    gl.Renderer->ResetCameraClippingRange();
    total += TimeFrame(gl.Window);
  }
  messages->ThrowIfError("render");
  stats["frames"] = args.Frames;
  stats["ms_per_frame"] = total / args.Frames;
  return image;
}
}

int RunRender(int argc, char* argv[])
{
  RenderArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json stats;
  vtkSmartPointer<vtkCSGTree> tree =
    ReadSceneForRendering(args.Input, args.Optimize, messages, stats);
  stats["backend"] = args.Backend;
  vtkSmartPointer<vtkImageData> image = args.Backend == "gl"
    ? RenderGL(args, tree, messages, stats)
    : RenderCPU(args, tree, messages, stats);

  vtkDataArray* ids = image->GetPointData()->GetArray("PrimitiveId");
  long long hits = 0;
  for (vtkIdType p = 0; p < ids->GetNumberOfTuples(); ++p)
  {
    hits += ids->GetComponent(p, 0) >= 0;
  }
  stats["width"] = args.Width;
  stats["height"] = args.Height;
  stats["hit_pixels"] = hits;

  vtkNew<vtkPNGWriter> png;
  png->SetInputData(image);
  png->SetFileName(args.Output.c_str());
  png->Write();
  messages->ThrowIfError("'" + args.Output + "'");
  if (!args.Buffers.empty())
  {
    vtkNew<vtkXMLImageDataWriter> vti;
    vti->SetInputData(image);
    vti->SetFileName(args.Buffers.c_str());
    if (!vti->Write())
    {
      messages->ThrowIfError("'" + args.Buffers + "'");
      throw Error("'" + args.Buffers + "': cannot write the buffers");
    }
  }
  stats["time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::cout << std::setprecision(6) << "primitives            " << stats["primitives"] << "\n"
            << "nodes                 " << stats["nodes"] << " (height " << stats["tree_height"]
            << ")\n"
            << "image                 " << args.Width << "x" << args.Height << ", " << hits
            << " pixels hit\n";
  if (args.Backend == "gl")
  {
    std::cout << "gl_renderer           " << stats["gl_renderer"].get<std::string>() << "\n"
              << "ms_first_frame        " << stats["ms_first_frame"].get<double>() << "\n"
              << "ms_per_frame          " << stats["ms_per_frame"].get<double>() << " (mean of "
              << args.Frames << (args.Frames == 1 ? " frame)\n" : " frames)\n");
  }
  else
  {
    std::cout << "ms_per_frame          " << stats["ms_per_frame"].get<double>() << "\n"
              << "mean_steps_per_pixel  " << stats["mean_steps_per_pixel"].get<double>() << "\n";
  }
  std::cout << "wrote                 " << args.Output
            << (args.Buffers.empty() ? "" : " and " + args.Buffers) << std::endl;
  if (!args.Stats.empty())
  {
    WriteStats(stats, args.Stats);
  }
  return 0;
}
}
