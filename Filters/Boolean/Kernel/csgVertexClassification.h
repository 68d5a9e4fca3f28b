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

/**
 * CSGVERTICES in a leaf (QuickCSG Fig. 5 with §6.4): the order-1, -2 and -3 candidates owned by
 * the cell, their indicator vectors by winding numbers (the exact ISINSIDE), the isFinal1/2/3
 * predicates, and the looplets of those kept.
 */
void CsgVertices(
  const Topology& topology, const BooleanFunction& f, const KdCell& cell, ExplorationBuffers& out);

/** A vertex by its definition (see OutputVertex) as an exact point, prepared for
 * side tests. */
ImplicitPoint ExactVertex(const Topology& topology, const OutputVertex& vertex);

/** The cell has one input undecided: every vertex of it that the cell owns is final (order 1). */
void CopyVertices(
  const Topology& topology, const BooleanFunction& f, const KdCell& cell, ExplorationBuffers& out);
}

#endif
