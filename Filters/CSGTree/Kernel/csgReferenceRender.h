// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgReferenceRender_h
#define csgReferenceRender_h

#include "csgScene.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace csg
{
/** A camera in vtkCamera's meaning: position, focal point, view up, vertical view angle. */
struct RenderCamera
{
  Vec3 Position{ 0, 0, 1 };
  Vec3 FocalPoint{ 0, 0, 0 };
  Vec3 ViewUp{ 0, 1, 0 };
  double ViewAngle = 30; // degrees
  /** Frame the scene's bounds along the view direction first, as vtkRenderer::ResetCamera. */
  bool ResetCamera = true;
};

struct ReferenceRenderOptions
{
  int Width = 300, Height = 300;
  RenderCamera Camera;
  std::array<double, 3> Background{ { 0, 0, 0 } }; // RGB in [0, 1] of the pixels that miss
  int NumberOfThreads = 0;                         // 0: all hardware threads
  /** Called with a fraction in [0, 1] on the caller's thread; returning false aborts. */
  std::function<bool(double)> Progress;
};

/** The buffers of one image, pixel (i, j) at j * Width + i with j = 0 the bottom row. */
struct ReferenceImage
{
  bool Ok = false;
  std::string ErrorMessage; // set when Ok is false: a bad camera or "aborted"
  std::string Warning;      // set when the view up was replaced (parallel to the view)
  int Width = 0, Height = 0;
  std::vector<int32_t> PrimitiveId; // -1 where the ray misses
  std::vector<int32_t> FaceId;      // -1 where the ray misses
  std::vector<float> Depth;         // distance from the camera; +inf where the ray misses
  std::vector<float> Normal;        // 3 per pixel, outward at the hit
  std::vector<uint8_t> RGB;         // 3 per pixel: headlight shading in the primitive colour
  std::vector<int32_t> Steps;       // traversal iterations per pixel
  double MeanStepsPerPixel = 0, Milliseconds = 0;
  RenderCamera Camera; // the camera used (after ResetCamera; the view up made orthogonal)
};

/**
 * The CPU reference of the GPU ray tracer: one ray per pixel through the single-hit traversal
 * of the CSG tree layout paper, threaded over pixels. Requires Scene::Finalize().
 */
ReferenceImage RenderReference(const Scene& scene, const ReferenceRenderOptions& options);
}

#endif
