// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgTreeToMesh_h
#define csgTreeToMesh_h

#include "csgNaryBoolean.h"
#include "csgPrimitiveTessellation.h"
#include "csgScene.h"
#include "csgSceneOpenSCAD.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
struct TreeToMeshOptions
{
  TessellationOptions Tessellation;
  /** Per primitive (by id), where given: replaces Tessellation for it (an OpenSCAD file's
   * $fn/$fa/$fs, which may differ from one primitive to the next). */
  std::vector<TessellationOptions> PrimitiveTessellation;
  /** The QuickCSG paper's grouping factor G (§9.2): going up the tree, a node whose subtrees
   * hold G meshes or more is computed at once; 2 is binary evaluation, 0 means infinity (the
   * whole tree as one n-ary function). The paper's optimum on OpenSCAD models is 8. */
  int GroupingFactor = 8;
  /** Rebalance runs of one operation before grouping (with G > 0): a chain such as an
   * OpenSCAD difference of many holes then cuts its large result once instead of at every
   * step. Off evaluates the tree in the order it was written. */
  bool Rebalance = true;
  NaryBooleanOptions Boolean;
};

struct TreeToMeshResult
{
  bool Ok = false;
  std::string ErrorMessage;
  Mesh Surface;                     // the exact boundary of the tessellated tree
  std::vector<int32_t> PrimitiveId; // per facet: the ray tracer's primitive id ...
  std::vector<int32_t> FaceId;      // ... and face id, so a picked pixel maps to facets
  std::vector<uint8_t> Flipped;     // per facet: orientation reversed from its primitive's
  int64_t Booleans = 0;             // n-ary operations run
  bool WholeTreeAtOnce = false;     // the cascade refused a rounded result: computed again at once
  int64_t Errors = 0;               // kernel inconsistencies, summed
  double Seconds = 0;
};

/**
 * One CSG model, both ways: the tree that the ray tracer previews, as its exact mesh. Each
 * leaf becomes a closed polyhedron; the tree becomes n-ary expressions over them, evaluated
 * bottom-up with grouping factor G (iterative: trees may be deep). Empty intermediate results
 * are folded symbolically (A | {} = A, A & {} = {}, ...). Where a boolean refuses an
 * intermediate result (rounded to doubles, it may have a fin flat on the next grid), the
 * whole tree is computed again as one n-ary boolean, with no rounding before the end. After each
 * boolean, the pieces of each primitive facet are merged and tessellated again as one region, so
 * that the next one does not cut the slivers of the last one's tessellation.
 */
TreeToMeshResult TreeToMesh(const Scene& scene, const TreeToMeshOptions& options);

/** The tessellation of a primitive under OpenSCAD's $fn/$fa/$fs rule. */
TessellationOptions OpenSCADTessellation(const OpenSCADFacets& facets);

/** TreeToMeshOptions::PrimitiveTessellation from an OpenSCAD file's $fn/$fa/$fs per
 * primitive. */
std::vector<TessellationOptions> OpenSCADTessellations(const std::vector<OpenSCADFacets>& facets);
}

#endif
