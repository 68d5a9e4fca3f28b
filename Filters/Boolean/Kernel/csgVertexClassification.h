// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgVertexClassification_h
#define csgVertexClassification_h

#include "csgBooleanFunction.h"
#include "csgKdCell.h"
#include "csgTopologyPass.h"

#include <vector>

namespace csg
{
/** The polygon of facet `f` clipped to the closed `box` (infinite sides ignored). */
void ClipFacet(const Topology& topology, int32_t f, const Box& box, std::vector<Vec3>& polygon);

/** A point of input `mesh` to aim local rays at (QuickCSG §6.4): inside the convex `region`,
 * on one of the input's `facets` (ascending, every facet of `mesh` meeting the region), which
 * the target keeps as the range [Begin, End) of that list. */
struct RayTarget
{
  Vec3 Aim;
  int32_t Facet = -1;
  const int32_t* Begin = nullptr;
  const int32_t* End = nullptr;
};
RayTarget FindRayTarget(
  const Topology& topology, const FacetList& facets, const Box& region, int mesh);

/**
 * ISINSIDE / local ray shooting (QuickCSG §6.3-6.4): is `x` (in the target's region) inside
 * the target's input? The segment x -> target never leaves the region, so the nearest hit
 * among the input's facets there decides; no global ray is shot.
 */
bool IsInside(const Topology& topology, const RayTarget& target, const Vec3& x);

/**
 * CSGVERTICES in a leaf (QuickCSG Fig. 5 with §6.4): the order-1, -2 and -3 candidates owned by
 * the cell, their indicator vectors by local ray shooting, the isFinal1/2/3 predicates, and the
 * looplets of those kept.
 */
void CsgVertices(
  const Topology& topology, const BooleanFunction& f, const KdCell& cell, ExplorationBuffers& out);

/** Exact mode: a vertex by its definition (see OutputVertex) as an exact point, prepared for
 * side tests. */
ImplicitPoint ExactVertex(const Topology& topology, const OutputVertex& vertex);

/** The cell has one input undecided: every vertex of it that the cell owns is final (order 1). */
void CopyVertices(
  const Topology& topology, const BooleanFunction& f, const KdCell& cell, ExplorationBuffers& out);
}

#endif
