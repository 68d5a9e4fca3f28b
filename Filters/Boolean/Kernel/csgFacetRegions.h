// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgFacetRegions_h
#define csgFacetRegions_h

#include "csgMesh.h"

#include <cstdint>
#include <vector>

namespace csg
{
/**
 * Facets of `mesh` with the same label (one plane each: the pieces that booleans left of one
 * facet of a primitive) merged into one polygon with holes and triangulated again as a whole
 * (TriangulateWinding: a constrained Delaunay triangulation with exact predicates, projected
 * along the region's largest normal coordinate), so that a cascade of booleans does not pile
 * the slivers of each step's tessellation onto the next one. Points only merged facets used
 * are dropped. A region whose boundary does not close into loops, or that its rounded points
 * leave no longer simple in its projection, keeps its facets. Returns, per facet of the new
 * mesh, the old facet it comes from (one of its region for a merged one).
 */
std::vector<int64_t> RetessellateRegions(Mesh& mesh, const std::vector<int64_t>& labels);
}

#endif
