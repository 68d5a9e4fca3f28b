// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgSheetCrossings_h
#define csgSheetCrossings_h

#include "csgCoincidentSheets.h"

#include <cstdint>
#include <vector>

namespace csg
{
/**
 * Before the coincident sheets' overlay: the edges of the boundary (SheetBoundary)
 * of each group of output polygons on one exact plane (`groups`, polygon indices) are split
 * where a corner of the boundary lies inside one, and where two cross, at a new point (their
 * crossing, rounded as vertices are).
 * Every polygon that walks a split edge is split with it, the walls along the sheets' edges
 * too, so the surface stays closed, and the group's loops meet only at common points: their
 * overlay needs no point of its own. Decided by the coplanar predicates on the vertices' exact
 * definitions (`vertexOf`, for the points there were); new points are appended, their
 * positions in grid steps to `newSteps`. Returns, per polygon, whether it now visits a point
 * twice (a fin split at its tip: SimpleParts).
 */
std::vector<uint8_t> SplitSheetCrossings(const Topology& topology,
  const std::vector<std::vector<int64_t>>& groups, const OutputVertexOf& vertexOf,
  OutputPolygons& polygons, std::vector<Vec3>& newSteps);

/** The boundary of the polygons `members` of one plane: their edges walked more often one way
 * than the other, that many times, as closed loops that visit no point twice. */
std::vector<std::vector<int64_t>> SheetBoundary(
  const OutputPolygons& polygons, const std::vector<int64_t>& members);

/** Polygon `k` with the edges it walks both ways dropped, as loops that visit no point twice:
 * none, or a smaller fin, for a fin split at its tip. */
std::vector<std::vector<int64_t>> SimpleParts(const OutputPolygons& polygons, int64_t k);
}

#endif
