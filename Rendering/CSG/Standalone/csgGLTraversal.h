// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgGLTraversal_h
#define csgGLTraversal_h

#include "csgGpuLayout.h"
#include "csgViewCamera.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
/**
 * vtkOpenGLCSGMapper's per-fragment traversal without VTK, for any current OpenGL 3.3
 * context (EGL in csgEglBenchmark, GLX beside OpenCSG in csgRayTracingBenchmark): the same
 * glsl/vtkCSGTraversalFS.glsl and vtkCSGPrimitives.glsl, their //VTK:: tags filled as the
 * mapper and VTK's shader cache fill them, the same texture buffers (csgGpuLayout.h) and
 * uniforms, drawn as one full-viewport quad into an off-screen target of its own. Lit by
 * one headlight. GL objects are made by Build() and freed by the destructor, both with
 * the context current. A layout of FlattenInstancesForGpu draws in satellites mode (the
 * mapper's CSG_SATELLITES), whose moving instances UpdateInstances() re-uploads.
 */
class GLTraversal
{
public:
  GLTraversal() = default;
  GLTraversal(const GLTraversal&) = delete;
  GLTraversal& operator=(const GLTraversal&) = delete;
  ~GLTraversal();

  /**
   * Uploads the layout, builds the program for its height and a width x height target.
   * False with *error set when the shader does not build or the target is incomplete.
   */
  bool Build(const GpuLayout& layout, int width, int height, std::string* error);

  /**
   * Satellites mode: takes the top-level BVH and the instance records of layout, made from
   * the objects Build() had (moved instances), re-uploading only them (the buffers from
   * BVHRoot on). False, nothing changed, when layout's objects part is not the built one.
   */
  bool UpdateInstances(const GpuLayout& layout);

  /** Shades the frame seen by camera into the target (unfinished: glFinish to time it). */
  void DrawColour(const ViewCamera& camera);

  /** The primitive under each pixel (origin lower left), -1 on a miss; waits for the GPU. */
  std::vector<int> PrimitiveIds(const ViewCamera& camera);

  /** The last colour frame as rows of RGB bytes, top row first (as PPM stores them). */
  std::vector<uint8_t> ReadColour();

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }

private:
  void Draw(const ViewCamera& camera, bool ids);

  int Width = 0, Height = 0;
  int32_t Root = -1;
  int32_t InstanceCount = 0, BVHRoot = -1, InstanceFirst = -1; // satellites mode's
  size_t ObjectPrimitiveTexels = 0;                            // what UpdateInstances keeps
  unsigned int Program = 0, VertexArray = 0;
  unsigned int Buffers[3] = {}, Textures[3] = {}; // nodes, bounds, primitives
  unsigned int Framebuffer = 0, ColourTarget = 0, IdTarget = 0;
};

/**
 * Satellites mode's layout of scene as it is now: its objects under a top-level BVH built
 * over the instances' current transforms (rebuilt, not refitted: csgTopLevelBVH.h).
 */
GpuLayout FlattenObjectSceneForGpu(const ObjectScene& scene);

/**
 * Orbit time per frame of the benchmarks' animated Satellites (0.1 to 0.4 radians): a
 * rebuild costs the same for any step, and a check after a frame or two then sees every
 * satellite moved by pixels.
 */
constexpr double SatellitesTimePerFrame = 0.5;

/** "GL_RENDERER | GL_VERSION" of the current context. */
std::string GLRendererString();

/** The bound read framebuffer as rows of RGB bytes, top row first (as PPM stores them). */
std::vector<uint8_t> ReadRGB(int width, int height);

/** Writes rows of RGB bytes, top row first, as a binary PPM; false if it cannot. */
bool WritePPM(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);
}

#endif
