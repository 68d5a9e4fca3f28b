// SPDX-License-Identifier: BSD-3-Clause
// Triangulation of the exact kernel's planar loops: a constrained Delaunay triangulation of the
// loops projected along their plane's largest normal coordinate, with exact predicates (CGAL's)
// on the output positions, which are lattice points and so exact in doubles, or where rounding
// made the loops cross, on the vertices' exact points. The region kept is where the loops'
// winding number is positive (or negative), counted across the constraints.
#ifndef csgExactTriangulation_h
#define csgExactTriangulation_h

#include "csgExactPredicates.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace csg
{
/**
 * Appends triangles (three point ids each, counter-clockwise around `normal`) covering where the
 * loops `loopPoints[loopOffsets[l] .. loopOffsets[l+1])` wind around `normal` once (minus once:
 * `negative`). The loops wind at most once either way, never negatively unless `negatives`
 * (sheets of both orientations): where they do, or cross away from their points (a crossing
 * would need a new point), or two ids share a position, or a point lies inside another loop's
 * edge, the answer is false: rounding may have made that, which the exact points settle.
 */
bool TriangulateWinding(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const Vec3* positions, const Vec3& normal, bool negatives,
  bool negative, std::vector<int32_t>& triangles);

/** The same on the exact points of the vertices, `vertex(id)` (points inside edges then split
 * them; ids at one point are one, named by the first), where rounding made the loops cross,
 * touch or turn; the triangles are then on the rounded positions as they are (some may be
 * flipped by a fraction of a lattice unit). */
bool TriangulateWindingExactly(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const std::function<ImplicitPoint(int32_t)>& vertex,
  const Vec3& normal, bool negatives, bool negative, std::vector<int32_t>& triangles);
}

#endif
