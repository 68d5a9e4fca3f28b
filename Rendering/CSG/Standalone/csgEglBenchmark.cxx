// SPDX-License-Identifier: BSD-3-Clause
// csgEglBenchmark: vtkOpenGLCSGMapper's GLSL traversal on a headless EGL context, without
// VTK or a display: a scene file or a paper scene (Ulyanov et al., Table 2), frames on a
// camera orbit, ms_per_frame and the GL renderer. --check compares the primitive under
// every pixel with the C++ reference traversal (csgTraversal) instead of timing.
// Satellites are drawn as the paper times them (unless --flatten): independent objects
// under a top-level BVH, moving every frame, so that a frame is an update (BVH rebuild and
// upload) and a draw.
#include "csgEglContext.h"
#include "csgGLTraversal.h"
#include "csgPaperScenes.h"
#include "csgSceneJSON.h"
#include "csgTreeOptimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

namespace
{
struct Options
{
  std::string Scene, Paper = "cheese", Platform = "auto", Image;
  int Variant = 0, Count = 0, Width = 1280, Height = 720, Frames = 10;
  bool Optimize = true, Check = false, Flatten = false;
  /** Satellites as objects under a top-level BVH, animated (the paper's way). */
  bool Animated() const
  {
    return this->Scene.empty() && this->Paper == "satellites" && !this->Flatten;
  }
};

void PrintUsage(const char* program)
{
  std::printf(
    "usage: %s [SCENE.csg.json | --paper city|cheese|satellites [--variant a|b|c | --count N]]\n"
    "          [--size WxH] [--frames N] [--no-optimize] [--platform "
    "auto|device|surfaceless|default]\n"
    "          [--image OUT.ppm] [--check] [--flatten]\n"
    "Draws frames with vtkOpenGLCSGMapper's traversal shader on a 20 degree orbit and prints\n"
    "ms_per_frame (default: cheese variant a at 1280x720, 10 frames, optimized). --check\n"
    "compares the primitive under each pixel with the C++ reference (exit 1 under 99.5%%).\n"
    "Satellites: objects under a top-level BVH, the orbits advanced each frame (update: BVH\n"
    "rebuilt and uploaded; --check after the frames' updates); --flatten: one static tree.\n",
    program);
}

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool Fail(const std::string& message)
{
  std::fprintf(stderr, "csgEglBenchmark: %s\n", message.c_str());
  return false;
}

bool Parse(int argc, char* argv[], Options& o)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if ((arg == "--paper" || arg == "--variant" || arg == "--count" || arg == "--size" ||
          arg == "--frames" || arg == "--platform" || arg == "--image") &&
      !hasValue)
    {
      return Fail(arg + " needs a value");
    }
    if (arg == "--paper")
    {
      o.Paper = argv[++i];
    }
    else if (arg == "--variant")
    {
      const std::string v = argv[++i];
      o.Variant = v == "a" ? 0 : v == "b" ? 1 : v == "c" ? 2 : -1;
    }
    else if (arg == "--count")
    {
      o.Count = std::atoi(argv[++i]);
    }
    else if (arg == "--size")
    {
      if (std::sscanf(argv[++i], "%dx%d", &o.Width, &o.Height) != 2)
      {
        return Fail("--size needs WxH");
      }
    }
    else if (arg == "--frames")
    {
      o.Frames = std::atoi(argv[++i]);
    }
    else if (arg == "--platform")
    {
      o.Platform = argv[++i];
    }
    else if (arg == "--image")
    {
      o.Image = argv[++i];
    }
    else if (arg == "--no-optimize")
    {
      o.Optimize = false;
    }
    else if (arg == "--flatten")
    {
      o.Flatten = true;
    }
    else if (arg == "--check")
    {
      o.Check = true;
    }
    else if (arg[0] != '-' && o.Scene.empty())
    {
      o.Scene = arg;
    }
    else
    {
      return Fail("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (o.Variant < 0 || o.Frames < 1 || o.Width < 1 || o.Height < 1 || o.Width > 16384 ||
    o.Height > 16384)
  {
    return Fail("--variant is a, b or c; --frames, --size positive (at most 16384 a side)");
  }
  return true;
}

/**
 * The scene to draw and its name, and the satellites when animated (scene is then their
 * flattened tree, the reference); false (message printed) when it cannot be made.
 */
bool LoadScene(
  const Options& o, csg::Scene& scene, csg::SatelliteScene& satellites, std::string& name)
{
  if (!o.Scene.empty())
  {
    std::string error;
    name = o.Scene;
    return csg::ReadSceneJSONFile(o.Scene, scene, &error) || Fail(error);
  }
  if (o.Paper != "city" && o.Paper != "cheese" && o.Paper != "satellites")
  {
    return Fail("unknown paper scene '" + o.Paper + "' (city, cheese, satellites)");
  }
  const csg::PaperScene paper = o.Paper == "city" ? csg::PaperScene::City
    : o.Paper == "cheese"                         ? csg::PaperScene::Cheese
                                                  : csg::PaperScene::Satellites;
  const int size = o.Count > 0 ? o.Count : csg::PaperSceneSize(paper, o.Variant);
  name = o.Paper +
    (o.Count > 0 ? " " + std::to_string(o.Count) : std::string("-") + char('a' + o.Variant));
  if (paper == csg::PaperScene::Satellites)
  {
    satellites = csg::MakeSatellites(size);
    scene = satellites.Flatten();
    return true;
  }
  scene = paper == csg::PaperScene::City ? csg::MakeCity(size) : csg::MakeCheese(size);
  return true;
}

/**
 * The GPU ids against the reference at every pixel; with firstMovingId >= 0 also at the
 * pixels where either has a moving primitive (a satellite: few pixels, which the overall
 * agreement would hide), so that the check fails if the GPU misplaced them.
 */
bool Check(csg::GLTraversal& gl, const csg::Scene& scene, const csg::ViewCamera& camera,
  int firstMovingId = -1)
{
  const std::vector<int> gpu = gl.PrimitiveIds(camera);
  const std::vector<int> reference =
    csg::ReferencePrimitiveIds(scene, camera, gl.GetWidth(), gl.GetHeight());
  size_t same = 0, hits = 0, gpuHits = 0, moving = 0, movingSame = 0;
  for (size_t p = 0; p < gpu.size(); ++p)
  {
    same += gpu[p] == reference[p];
    hits += reference[p] >= 0;
    gpuHits += gpu[p] >= 0;
    if (firstMovingId >= 0 && std::max(gpu[p], reference[p]) >= firstMovingId)
    {
      ++moving;
      movingSame += gpu[p] == reference[p];
    }
  }
  const double agreement = double(same) / gpu.size();
  std::printf("check           %zu pixels: reference hits %zu, GPU hits %zu, PrimitiveId "
              "agreement %.4f\n",
    gpu.size(), hits, gpuHits, agreement);
  if (hits * 100 < gpu.size())
  {
    return Fail("the reference hits under 1% of the pixels: nothing to compare");
  }
  if (agreement < 0.995)
  {
    return Fail("PrimitiveId agreement under 0.995");
  }
  if (firstMovingId < 0)
  {
    return true;
  }
  const double movingAgreement = moving ? double(movingSame) / moving : 0;
  std::printf("check           %zu pixels on moving primitives (ids from %d): agreement %.4f\n",
    moving, firstMovingId, movingAgreement);
  return (moving >= 10 || Fail("under 10 pixels on moving primitives: nothing to compare")) &&
    (movingAgreement >= 0.9 || Fail("PrimitiveId agreement on moving primitives under 0.9"));
}
}

int main(int argc, char* argv[])
{
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help"))
    {
      PrintUsage(argv[0]);
      return 0;
    }
  }
  Options o;
  csg::Scene scene;
  csg::SatelliteScene satellites;
  std::string name;
  if (!Parse(argc, argv, o) || !LoadScene(o, scene, satellites, name))
  {
    return 2;
  }
  if (scene.Root < 0 ||
    !std::isfinite(csg::Norm(scene.Bounds[scene.Root].hi - scene.Bounds[scene.Root].lo)))
  {
    Fail("'" + name + "' is empty or unbounded: nothing to frame");
    return 1;
  }
  const bool animated = o.Animated();
  const auto optimizeStart = std::chrono::steady_clock::now();
  if (o.Optimize && animated)
  {
    // Each object on its own: its primitives keep their ids (as in the flattened tree).
    for (csg::Scene& object : satellites.Objects)
    {
      object = csg::OptimizeTree(object);
    }
  }
  else if (o.Optimize)
  {
    scene = csg::OptimizeTree(scene);
  }
  const double optimizeSeconds = Seconds(optimizeStart);

  csg::EglContext context;
  std::string error;
  if (!context.Create(o.Platform, &error))
  {
    Fail("no EGL OpenGL context: " + error);
    return 1;
  }
  std::printf("gl_renderer     %s\negl_platform    %s\n", csg::GLRendererString().c_str(),
    context.GetPlatform().c_str());
  int height = scene.Height();
  if (animated)
  {
    height = 0;
    for (const csg::Scene& object : satellites.Objects)
    {
      height = std::max(height, object.Height());
    }
  }
  std::printf("scene           %s: %zu primitives, %s height %d%s\n", name.c_str(),
    scene.Primitives.size(), animated ? "satellites mode (top-level BVH), object" : "tree", height,
    o.Optimize ? (" (optimized in " + std::to_string(optimizeSeconds) + " s)").c_str()
               : " (not optimized)");

  const auto buildStart = std::chrono::steady_clock::now();
  const csg::GpuLayout layout =
    animated ? csg::FlattenObjectSceneForGpu(satellites) : csg::FlattenForGpu(scene);
  csg::GLTraversal gl;
  if (!gl.Build(layout, o.Width, o.Height, &error))
  {
    Fail(error);
    return 1;
  }
  glFinish();
  std::printf("build_ms        %.1f (layout, upload, shader)\n", 1e3 * Seconds(buildStart));

  // Satellites move along their orbits to the frame's time: a new BVH, re-uploaded.
  const auto update = [&](int frame) {
    satellites.SetTime(csg::SatellitesTimePerFrame * frame);
    const bool updated = gl.UpdateInstances(csg::FlattenObjectSceneForGpu(satellites));
    glFinish();
    return updated || Fail("the instances could not be updated");
  };
  const csg::Box bounds = scene.Bounds[scene.Root]; // of the first frame, for every camera
  if (o.Check && animated)
  {
    // The last frame's time and camera, against the flattened scene at that time.
    for (int frame = 1; frame <= o.Frames; ++frame)
    {
      if (!update(frame))
      {
        return 1;
      }
    }
    const csg::ObjectInstance& planet = satellites.Instances[0];
    const int firstSatelliteId =
      static_cast<int>(satellites.Objects[planet.Object].Primitives.size());
    return Check(gl, satellites.Flatten(), csg::FrameBounds(bounds, 20), firstSatelliteId) ? 0 : 1;
  }
  if (o.Check)
  {
    return Check(gl, scene, csg::FrameBounds(bounds, 0)) ? 0 : 1;
  }
  // The first frame finishes building the program on some drivers: not timed.
  gl.DrawColour(csg::FrameBounds(bounds, 0));
  glFinish();
  if (!o.Image.empty() && !csg::WritePPM(o.Image, o.Width, o.Height, gl.ReadColour()))
  {
    Fail("cannot write '" + o.Image + "'");
    return 1;
  }
  double updateSeconds = 0;
  const auto framesStart = std::chrono::steady_clock::now();
  for (int frame = 1; frame <= o.Frames; ++frame)
  {
    if (animated)
    {
      const auto updateStart = std::chrono::steady_clock::now();
      if (!update(frame))
      {
        return 1;
      }
      updateSeconds += Seconds(updateStart);
    }
    gl.DrawColour(csg::FrameBounds(bounds, 20.0 * frame / o.Frames));
    glFinish();
  }
  const double ms = 1e3 * Seconds(framesStart) / o.Frames;
  std::printf("ms_per_frame    %.2f (mean of %d frames at %dx%d, %.1f FPS)\n", ms, o.Frames,
    o.Width, o.Height, 1e3 / ms);
  if (animated)
  {
    const double updateMs = 1e3 * updateSeconds / o.Frames;
    std::printf("update_ms       %.2f (orbits advanced, BVH rebuilt, instances uploaded)\n"
                "draw_ms         %.2f\n",
      updateMs, ms - updateMs);
  }
  return 0;
}
