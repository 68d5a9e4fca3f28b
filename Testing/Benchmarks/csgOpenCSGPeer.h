// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenCSGPeer_h
#define csgOpenCSGPeer_h

#include "csgSumOfProducts.h"
#include "csgViewCamera.h"

#include <memory>
#include <string>
#include <vector>

namespace csg
{
/**
 * The peer of the ray-tracing benchmark: OpenCSG 1.5 (the image-based CSG renderer behind
 * OpenSCAD's preview) drawing a scene's sum of products as OpenSCAD does. Per product,
 * OpenCSG::render() puts the product's depth into the depth buffer, then a lit pass with
 * glDepthFunc(GL_EQUAL) draws its primitives' colours; the depth test merges the
 * products. Primitives are tessellated (csgPrimitiveTessellation), convex ones cut to the
 * scene's bounds (OpenCSG fails on primitives past the near plane), into one vertex buffer.
 * Needs a current compatibility context with depth and stencil (csgGlxWindow) on which
 * glewInit() succeeded.
 */
class OpenCSGPeer
{
public:
  OpenCSGPeer();
  OpenCSGPeer(const OpenCSGPeer&) = delete;
  OpenCSGPeer& operator=(const OpenCSGPeer&) = delete;
  ~OpenCSGPeer();

  /**
   * Tessellates (circles in `resolution` segments) and uploads the primitives used.
   * algorithm, depthComplexity: OpenCSG's AlgorithmSetting and DepthComplexitySetting.
   */
  void Build(const Scene& scene, const SumOfProducts& products, int resolution, int algorithm,
    int depthComplexity);

  /** One frame into the current framebuffer (unfinished: glFinish to time it). */
  void Draw(const ViewCamera& camera, int width, int height);

  /** Per pixel (origin lower left) after Draw: whether a product covers it. */
  std::vector<bool> Coverage(int width, int height);

  /** Triangles in the vertex buffer. */
  long long GetNumberOfTriangles() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
