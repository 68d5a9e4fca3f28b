// SPDX-License-Identifier: BSD-3-Clause
// The CSG ray-tracing paper's scenes (Ulyanov et al., Table 2) at 1280x720, without (-) and
// with (+) the tree optimizer, drawn three ways in one run:
//   cpu      the C++ reference traversal, threaded (steps per pixel, frame time);
//   glsl     vtkOpenGLCSGMapper's traversal shader (csgGLTraversal) in a GLX context;
//            Satellites in its satellites mode as the paper times them: objects under a
//            top-level BVH, the orbits advanced, the BVH rebuilt and uploaded every frame;
//   opencsg  the peer, OpenCSG 1.5 (OpenSCAD's preview renderer) drawing the tree's sum of
//            products (csgSumOfProducts), skipped when the products exceed a cap.
// Printed next to the paper's GTX 680 frame rates, with the GL renderer string. A program,
// not a test. Expensive CPU configurations trace a regular subset of the pixels (the stride
// is printed) and extrapolate the frame time; steps per pixel are over the traced rays. GL
// frames follow a 20 degree orbit; ms_per_frame is their mean after one untimed frame.
// --budget bounds the seconds each figure may take (CPU: a coarser stride; GL: fewer frames).
#include "csgGLTraversal.h"
#include "csgGlxWindow.h"
#include "csgOpenCSGPeer.h"
#include "csgPaperScenes.h"
#include "csgSumOfProducts.h"
#include "csgTraversal.h"
#include "csgTreeOptimizer.h"
#include "csgViewCamera.h"

#include <GL/glew.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace
{
using csg::Vec3;
int Width = 1280, Height = 720; // the paper's; --size changes them for smoke runs
using Clock = std::chrono::steady_clock;

struct Camera
{
  Vec3 Position, Forward, Right, Up;
  double TanHalf;
};

/** The GL benchmark's first camera (csg::FrameBounds) as a pinhole for the CPU rays. */
Camera PinholeOf(const csg::ViewCamera& view)
{
  Camera c;
  c.Position = view.Position;
  c.Forward = view.Direction();
  c.Right = csg::Normalized(csg::Cross(c.Forward, view.ViewUp));
  c.Up = csg::Cross(c.Right, c.Forward);
  c.TanHalf = std::tan(0.5 * view.ViewAngle * 3.14159265358979323846 / 180.0);
  return c;
}

struct Frame
{
  double Seconds = 0; // for the traced rays
  double StepsPerRay = 0;
  double HitFraction = 0;
  int64_t Rays = 0;
};

Frame Trace(const csg::Scene& scene, const Camera& camera, int stride)
{
  const int columns = (Width + stride - 1) / stride, rows = (Height + stride - 1) / stride;
  std::atomic<int64_t> steps{ 0 }, hits{ 0 };
  tbb::enumerable_thread_specific<csg::TraversalStacks> stacks;
  const auto start = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& r) {
    csg::TraversalStacks& s = stacks.local();
    int64_t localSteps = 0, localHits = 0;
    for (int row = r.begin(); row < r.end(); ++row)
    {
      const double v = (2.0 * (row * stride + 0.5) / Height - 1.0) * camera.TanHalf;
      for (int column = 0; column < columns; ++column)
      {
        const double u =
          (2.0 * (column * stride + 0.5) / Width - 1.0) * camera.TanHalf * Width / Height;
        csg::Ray ray{ camera.Position,
          csg::Normalized(camera.Forward + u * camera.Right + v * camera.Up) };
        const csg::TraversalResult t = csg::Traverse(scene, ray, 0.0, s);
        localSteps += t.Steps;
        localHits += t.Nearest.Primitive >= 0;
      }
    }
    steps += localSteps;
    hits += localHits;
  });
  Frame f;
  f.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.Rays = static_cast<int64_t>(columns) * rows;
  f.StepsPerRay = double(steps) / f.Rays;
  f.HitFraction = double(hits) / f.Rays;
  return f;
}

/** The frame at a stride chosen from a coarse probe so that it takes about `budget` seconds. */
Frame Measure(const csg::Scene& scene, const Camera& camera, double budget, int& stride)
{
  const Frame probe = Trace(scene, camera, 40);
  const double perRay = probe.Seconds / probe.Rays;
  stride = 1;
  while (stride < 40 && perRay * (double(Width) * Height) / (stride * stride) > budget)
  {
    ++stride;
  }
  return Trace(scene, camera, stride);
}

double PeakMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

struct Case
{
  const char* Name;
  csg::PaperScene Scene;
  int Variant;
  double PaperMinus, PaperPlus; // GTX 680 FPS without / with the optimizer (0: N/A)
};

double Seconds(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/**
 * Mean milliseconds of up to `frames` frames on the orbit, after an untimed one (drivers
 * compile shaders at the first draw: seconds on llvmpipe), stopping once `budget` seconds
 * have passed; draw(camera) issues a frame.
 */
template <typename DrawFrame>
double TimeFrames(const csg::Box& bounds, int frames, double budget, DrawFrame draw)
{
  draw(csg::FrameBounds(bounds, 0));
  glFinish();
  const auto start = Clock::now();
  int timed = 0;
  while (timed < frames && (timed == 0 || Seconds(start) < budget))
  {
    ++timed;
    draw(csg::FrameBounds(bounds, 20.0 * timed / frames));
    glFinish();
  }
  return 1e3 * Seconds(start) / timed;
}

/**
 * The GLSL traversal's ms per frame, and its ids at the first camera; 0 if it failed. With
 * satellites, in satellites mode (their objects, bounds as the scene's): each frame first
 * advances the orbits and re-uploads the instances (*updateMs: their share), the ids are
 * at time 0, as the scene.
 */
double TimeTraversal(const csg::Scene& scene, int frames, double budget, std::vector<int>* ids,
  const std::string& image, csg::SatelliteScene* satellites = nullptr, double* updateMs = nullptr)
{
  csg::GLTraversal gl;
  std::string error;
  if (!gl.Build(satellites ? csg::FlattenObjectSceneForGpu(*satellites) : csg::FlattenForGpu(scene),
        Width, Height, &error))
  {
    std::fprintf(stderr, "glsl: %s\n", error.c_str());
    return 0;
  }
  int drawn = 0; // the untimed first frame (time 0, as built) included
  double updateSeconds = 0;
  const auto moveTo = [&](double time) {
    const auto start = Clock::now();
    satellites->SetTime(time);
    if (!gl.UpdateInstances(csg::FlattenObjectSceneForGpu(*satellites)))
    {
      std::fprintf(stderr, "glsl: the instances could not be updated\n");
    }
    glFinish();
    updateSeconds += Seconds(start);
  };
  const csg::Box& bounds = scene.Bounds[scene.Root];
  const double ms = TimeFrames(bounds, frames, budget, [&](const csg::ViewCamera& c) {
    if (satellites && drawn > 0)
    {
      moveTo(csg::SatellitesTimePerFrame * drawn);
    }
    ++drawn;
    gl.DrawColour(c);
  });
  if (satellites)
  {
    *updateMs = 1e3 * updateSeconds / std::max(1, drawn - 1);
    moveTo(0);
  }
  if (!image.empty())
  {
    gl.DrawColour(csg::FrameBounds(bounds, 0));
    csg::WritePPM(image, Width, Height, gl.ReadColour());
  }
  if (ids)
  {
    *ids = gl.PrimitiveIds(csg::FrameBounds(bounds, 0));
  }
  return ms;
}

struct PeerResult
{
  double Milliseconds = 0; // 0: skipped
  std::string Note;
};

/** How OpenCSG is run (its options, the caps on the products) and where its image goes. */
struct PeerOptions
{
  size_t MaxProducts = 2000;
  long long MaxLiterals = 4000000;
  int Resolution = 16;
  int Algorithm = 0;       // OpenCSG::Automatic: Goldfeather or SCS by convexity
  int DepthComplexity = 0; // OpenCSG::NoDepthComplexitySampling, as OpenSCAD runs it
  std::string Image;
};

/** OpenCSG on the scene's products, its coverage compared with the traversal's ids. */
PeerResult TimeOpenCSG(const csg::Scene& scene, const std::vector<int>& ids, int frames,
  double budget, const PeerOptions& options)
{
  PeerResult result;
  const auto start = Clock::now();
  const csg::SumOfProducts products = csg::NormalizeToProducts(scene, options.MaxLiterals);
  char note[160];
  if (!products.Complete)
  {
    std::snprintf(note, sizeof(note), "skipped (over %lld literals)", options.MaxLiterals);
    result.Note = note;
    return result;
  }
  if (products.Products.size() > options.MaxProducts)
  {
    std::snprintf(note, sizeof(note), "skipped (%zu products)", products.Products.size());
    result.Note = note;
    return result;
  }
  csg::OpenCSGPeer peer;
  peer.Build(scene, products, options.Resolution, options.Algorithm, options.DepthComplexity);
  const double setup = Seconds(start);
  const csg::Box& bounds = scene.Bounds[scene.Root];
  result.Milliseconds = TimeFrames(
    bounds, frames, budget, [&](const csg::ViewCamera& c) { peer.Draw(c, Width, Height); });
  peer.Draw(csg::FrameBounds(bounds, 0), Width, Height);
  if (!options.Image.empty())
  {
    csg::WritePPM(options.Image, Width, Height, csg::ReadRGB(Width, Height));
  }
  const std::vector<bool> covered = peer.Coverage(Width, Height);
  size_t same = 0;
  for (size_t p = 0; p < covered.size() && p < ids.size(); ++p)
  {
    same += covered[p] == (ids[p] >= 0);
  }
  std::snprintf(note, sizeof(note),
    "%zu products, %lld literals, %lld triangles, setup %.1f s, coverage = glsl on %.3f",
    products.Products.size(), static_cast<long long>(products.Literals),
    peer.GetNumberOfTriangles(), setup, ids.empty() ? 0.0 : double(same) / covered.size());
  result.Note = note;
  return result;
}

void PrintUsage(const char* program)
{
  std::printf(
    "usage: %s [--budget SECONDS] [--frames N] [--no-cpu] [--no-gl] [--max-products N]\n"
    "          [--max-literals N] [--resolution SEGMENTS] [--algorithm 0|1|2]\n"
    "          [--depth-complexity 0|1|2] [--size WxH] [--count N] [--images PREFIX]\n"
    "          [--flatten-satellites] [CASE...]\n"
    "CASE: city-a city-b city-c cheese-a cheese-b cheese-c satellites-a satellites-b.\n"
    "--size (default 1280x720) and --count (the scene size instead of the paper's) are for\n"
    "smoke runs. --budget: seconds per figure (CPU stride, GL frames; default 3).\n"
    "--algorithm, --depth-complexity: OpenCSG's settings (default 0 0: automatic, none).\n"
    "--images writes PREFIX<case>-glsl.ppm and PREFIX<case>-opencsg.ppm (first frame).\n"
    "Satellites: glsl in satellites mode, orbits advanced each frame (the update: top-level\n"
    "BVH rebuilt, instances uploaded); --flatten-satellites: one static tree, as cpu.\n"
    "The GL columns need an X display (xvfb-run -a -s \"-screen 0 1280x1024x24\").\n",
    program);
}
}

int main(int argc, char* argv[])
{
  double budget = 3;
  int frames = 5, count = 0;
  bool cpu = true, gl = true, flattenSatellites = false;
  PeerOptions peerOptions;
  std::string images;
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i)
  {
    const bool value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--budget") && value)
    {
      budget = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--frames") && value)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--max-products") && value)
    {
      peerOptions.MaxProducts = std::strtoull(argv[++i], nullptr, 10);
    }
    else if (!std::strcmp(argv[i], "--max-literals") && value)
    {
      peerOptions.MaxLiterals = std::atoll(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--size") && value)
    {
      if (std::sscanf(argv[++i], "%dx%d", &Width, &Height) != 2 || Width < 1 || Height < 1)
      {
        std::fprintf(stderr, "--size needs WxH\n");
        return 2;
      }
    }
    else if (!std::strcmp(argv[i], "--count") && value)
    {
      count = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--resolution") && value)
    {
      peerOptions.Resolution = std::max(3, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--algorithm") && value)
    {
      peerOptions.Algorithm = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--depth-complexity") && value)
    {
      peerOptions.DepthComplexity = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--images") && value)
    {
      images = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--no-cpu"))
    {
      cpu = false;
    }
    else if (!std::strcmp(argv[i], "--flatten-satellites"))
    {
      flattenSatellites = true;
    }
    else if (!std::strcmp(argv[i], "--no-gl"))
    {
      gl = false;
    }
    else if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h"))
    {
      PrintUsage(argv[0]);
      return 0;
    }
    else
    {
      only.emplace_back(argv[i]);
    }
  }
  const Case cases[] = {
    { "city-a", csg::PaperScene::City, 0, 51, 57 },
    { "city-b", csg::PaperScene::City, 1, 8, 22 },
    { "city-c", csg::PaperScene::City, 2, 8.3, 21 },
    { "cheese-a", csg::PaperScene::Cheese, 0, 5.8, 128 },
    { "cheese-b", csg::PaperScene::Cheese, 1, 0.5, 32 },
    { "cheese-c", csg::PaperScene::Cheese, 2, 0, 4 },
    { "satellites-a", csg::PaperScene::Satellites, 0, 29, 65 },
    { "satellites-b", csg::PaperScene::Satellites, 1, 7, 15 },
  };
  std::unique_ptr<csg::GlxWindow> window;
  if (gl)
  {
    window.reset(new csg::GlxWindow);
    std::string error;
    if (!window->Create(Width, Height, &error) || glewInit() != GLEW_OK)
    {
      std::printf("GL columns skipped: %s\n", error.empty() ? "glewInit failed" : error.c_str());
      window.reset();
    }
  }
  std::printf(
    "%dx%d; cpu: reference traversal, %s; satellites: cpu and opencsg flattened, glsl %s\n", Width,
    Height, "frame times extrapolated from the traced stride",
    flattenSatellites ? "flattened (no top-level BVH, static)"
                      : "in satellites mode (top-level BVH, animated)");
  if (window)
  {
    std::printf("gl_renderer %s; %d frames per figure, opencsg circles in %d segments\n",
      csg::GLRendererString().c_str(), frames, peerOptions.Resolution);
  }
  std::printf("%-13s %8s %8s %8s %8s %9s %9s %9s %9s %8s %11s %9s %8s\n", "scene", "prims",
    "height", "opt s", "steps +", "cpu ms -", "cpu ms +", "glsl ms -", "glsl ms +", "opencsg",
    "opencsg/gl+", "paper FPS", "gl+/GTX");
  for (const Case& c : cases)
  {
    if (!only.empty() && std::find(only.begin(), only.end(), c.Name) == only.end())
    {
      continue;
    }
    const int size = count > 0 ? count : csg::PaperSceneSize(c.Scene, c.Variant);
    const bool animated = c.Scene == csg::PaperScene::Satellites && !flattenSatellites;
    csg::SatelliteScene satellites, optimizedSatellites;
    if (c.Scene == csg::PaperScene::Satellites)
    {
      satellites = csg::MakeSatellites(size);
    }
    const csg::Scene scene = c.Scene == csg::PaperScene::City ? csg::MakeCity(size)
      : c.Scene == csg::PaperScene::Cheese                    ? csg::MakeCheese(size)
                                                              : satellites.Flatten();
    if (animated)
    {
      optimizedSatellites = satellites;
      for (csg::Scene& object : optimizedSatellites.Objects)
      {
        object = csg::OptimizeTree(object);
      }
    }
    const auto optimizeStart = Clock::now();
    csg::TreeOptimizerStatistics stats;
    const csg::Scene optimized = csg::OptimizeTree(scene, csg::TreeOptimizerOptions(), &stats);
    const double optimizeSeconds = Seconds(optimizeStart);

    const csg::Box& bounds = scene.Bounds[scene.Root];
    double msMinus = 0, msPlus = 0, stepsPlus = 0;
    int strideMinus = 1, stridePlus = 1;
    if (cpu)
    {
      const Camera camera = PinholeOf(csg::FrameBounds(bounds, 0));
      const Frame minus = Measure(scene, camera, budget, strideMinus);
      const Frame plus = Measure(optimized, camera, budget, stridePlus);
      msMinus = 1e3 * minus.Seconds * strideMinus * strideMinus;
      msPlus = 1e3 * plus.Seconds * stridePlus * stridePlus;
      stepsPlus = plus.StepsPerRay;
    }
    double glMinus = 0, glPlus = 0, updateMinus = 0, updatePlus = 0;
    PeerResult peer;
    if (window)
    {
      std::vector<int> ids;
      const std::string prefix = images.empty() ? "" : images + c.Name;
      glMinus = TimeTraversal(
        scene, frames, budget, nullptr, "", animated ? &satellites : nullptr, &updateMinus);
      glPlus =
        TimeTraversal(optimized, frames, budget, &ids, prefix.empty() ? "" : prefix + "-glsl.ppm",
          animated ? &optimizedSatellites : nullptr, &updatePlus);
      peerOptions.Image = prefix.empty() ? "" : prefix + "-opencsg.ppm";
      peer = TimeOpenCSG(scene, ids, frames, budget, peerOptions);
    }
    char paper[32], opencsg[32], ratio[32], versus[32];
    if (c.PaperMinus > 0)
    {
      std::snprintf(paper, sizeof(paper), "%.1f/%.0f", c.PaperMinus, c.PaperPlus);
    }
    else
    {
      std::snprintf(paper, sizeof(paper), "n/a/%.0f", c.PaperPlus);
    }
    std::snprintf(
      opencsg, sizeof(opencsg), peer.Milliseconds > 0 ? "%.0f" : "-", peer.Milliseconds);
    std::snprintf(ratio, sizeof(ratio), peer.Milliseconds > 0 && glPlus > 0 ? "%.1fx" : "-",
      peer.Milliseconds / glPlus);
    std::snprintf(versus, sizeof(versus), glPlus > 0 ? "%.3f" : "-", 1e3 / glPlus / c.PaperPlus);
    std::printf("%-13s %8zu %3d->%-3d %8.2f %8.1f %9.0f %9.0f %9.1f %9.1f %8s %11s %9s %8s\n",
      c.Name, scene.Primitives.size(), stats.HeightBefore, stats.HeightAfter, optimizeSeconds,
      stepsPlus, msMinus, msPlus, glMinus, glPlus, opencsg, ratio, paper, versus);
    std::printf("%-13s cpu strides %d / %d; opencsg: %s; peak %.0f MiB\n", "", strideMinus,
      stridePlus, peer.Note.empty() ? "not run" : peer.Note.c_str(), PeakMiB());
    if (animated && window)
    {
      std::printf(
        "%-13s glsl in satellites mode (top-level BVH, animated): update (BVH rebuild, upload) "
        "%.2f / %.2f ms of the frame\n",
        "", updateMinus, updatePlus);
    }
    std::fflush(stdout);
  }
  return 0;
}
