// SPDX-License-Identifier: BSD-3-Clause
// An input's polygons on the snap grid, for the topology pass: points the snap puts together
// welded, facets checked (enough corners, known points) and those not planar and convex on the
// grid triangulated, each in its own plane, never taken as planar (issue 11, item 4).
#ifndef csgInputPolygons_h
#define csgInputPolygons_h

#include "csgMesh.h"
#include "csgPlaneGeometry.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
/** A facet's plane by Newell's normal about its first corner, in floating point: for
 * directions and orientations that exact predicates do not decide. */
Plane FacetPlane(const Vec3* points, const int32_t* ids, int32_t count);

/** The facets of one input, numbered in its own arrays until all are concatenated. */
struct MeshFacets
{
  std::vector<int32_t> Offsets{ 0 };
  std::vector<int32_t> Points; // topology point ids
  std::vector<int64_t> InputCells;
};

/**
 * Points of one input that the snap puts on one grid point become one point, so that no edge
 * is left without length: a boolean's result has vertices closer than the next boolean's
 * grid step where its inputs nearly met (its positions are rounded finer than its own grid).
 * A facet reduced to two corners goes: it bounded nothing, and its neighbours across the two
 * edges left now share them. Writes the facets to `out` with their input cell ids in `cells`;
 * false (nothing written) when no two points coincide.
 */
bool WeldOnGrid(const Mesh& mesh, const GridPoint* grid, Mesh& out, std::vector<int64_t>& cells);

/** Facets of input `m` (its points from `firstPoint` in the topology, at `points` and on the
 * `grid`), triangulating those that are not planar and convex on the grid; an error message
 * for the first bad one, in facet order. */
std::string CollectFacets(const Mesh& mesh, const std::vector<int64_t>& cells, int m,
  const Vec3* points, const GridPoint* grid, int32_t firstPoint, MeshFacets& out);
}

#endif
