// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgGpuLayout_h
#define csgGpuLayout_h

#include "csgScene.h"
#include "csgTopLevelBVH.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
/**
 * A finalized Scene flattened into texel arrays for texture buffers, the input of the GLSL
 * traversal (glsl/vtkCSGTraversalFS.glsl reads them with texelFetch). Three buffers:
 *
 *   Nodes       RGBA32I, one texel per node: (type, left, right, parent). A leaf keeps its
 *               primitive id in place of left; the root's parent is -1. Types are NodeType.
 *   Bounds      RGBA32F, two texels per node: (lo, 0), (hi, 0), infinite sides clamped to
 *               +-GpuInfinity so that the shader never meets inf - inf.
 *   Primitives  RGBA32F, GpuPrimitiveTexels per primitive:
 *                 0  (type, R0, R1, has colour)     types are PrimitiveType
 *                 1  (A, 0)
 *                 2  (B, 0)
 *                 3  inverse transform row 0        identity without a transform: the
 *                 4  inverse transform row 1        shader always applies it
 *                 5  inverse transform row 2
 *                 6  colour RGBA
 *
 * Doubles become floats here: the GPU traces in single precision.
 *
 * Mesh leaves (MeshLeaf), each mesh once, after everything else in Nodes and after the
 * primitive records in Primitives. A leaf of a mesh keeps the root of its BVH in place of
 * its right child (-1 for other leaves):
 *
 *   Nodes       BVH node: (left child, 0, bounds, 0) inner, (triangles, count, bounds,
 *               facets) leaf, children as Nodes indices, bounds and triangles as Primitives
 *               texels, facets as the index of the leaf's first slot in the facet table
 *           then the facet table: four triangles' facet ids per texel, triangle k of the
 *               table at texel k / 4, component k % 4
 *   Primitives  per BVH node its (lo, 0), (hi, 0); per triangle its corners (a, 0), (b, 0),
 *               (c, 0) in object space, in the BVH's order
 *
 * Satellites (FlattenInstancesForGpu): the objects' trees one after the other in the three
 * buffers (node, child, parent and primitive ids shifted; each object root's parent is -1),
 * then the top-level BVH and the instances, appended to Nodes and Bounds so that the
 * shader needs no other buffer:
 *
 *   Nodes   BVHRoot + i        BVH node i: (left, right, first, count) of TopLevelBVH::Node,
 *                              children as BVH node indices
 *           InstanceFirst + k  instance k in BVH leaf order: (its object's root node, the
 *                              object's first primitive, the instance's first global
 *                              primitive id, 0); root -1 for an empty object
 *   Bounds  2 (BVHRoot + i)    BVH node i's (lo, 0), (hi, 0), clamped as node bounds
 *           2 InstanceFirst + 3k  instance k's object-from-world transform, rows 0..2
 *
 * Global primitive ids number the primitives instance by instance (in instance order),
 * each instance's in its object's order, as ObjectScene::Flatten does.
 */
struct GpuLayout
{
  std::vector<int32_t> Nodes;
  std::vector<float> Bounds;
  std::vector<float> Primitives;
  int32_t Root = -1; // -1 for satellites
  /** Longest root-to-leaf path in edges (of the highest object): sizes the stacks. */
  int32_t Height = 0;

  int64_t GlobalPrimitiveCount = 0; // the scene's, or over all instances
  /** Whether a primitive is a torus: the shader compiles its quartic in only then. */
  bool HasTorus = false;
  /** Whether a primitive is a mesh leaf: the shader compiles its BVH walk in only then. */
  bool HasMesh = false;

  // Satellites only; InstanceCount 0 otherwise.
  int32_t InstanceCount = 0;
  int32_t BVHRoot = -1;
  int32_t InstanceFirst = -1;
};

constexpr int GpuPrimitiveTexels = 7;

/** Stands for infinity on the GPU; the shader defines the same CSG_INF. */
constexpr float GpuInfinity = 1e30f;

/** Flattens scene, on which Finalize() succeeded; an empty scene gives empty arrays. */
GpuLayout FlattenForGpu(const Scene& scene);

/** Flattens finalized objects and their instances under bvh (built over the instances). */
GpuLayout FlattenInstancesForGpu(const std::vector<const Scene*>& objects,
  const std::vector<ObjectInstance>& instances, const TopLevelBVH& bvh);

/** The shader's defines for the primitives of layout (CSG_HAS_TORUS, CSG_HAS_MESH), each on
 * a line of its own after a newline. */
std::string GpuPrimitiveDefines(const GpuLayout& layout);

/** Stack sizes of the traversal for a tree of the given height (csgTraversal.h). */
struct GpuStackSizes
{
  int Actions, Hits, Times;
};
GpuStackSizes StackSizesForHeight(int32_t height);
}

#endif
