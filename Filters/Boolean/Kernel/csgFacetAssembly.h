// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgFacetAssembly_h
#define csgFacetAssembly_h

#include "csgKdCell.h"
#include "csgTopologyPass.h"

#include <vector>

namespace csg
{
/** What the facet assembly counts. */
struct FacetCounts
{
  int64_t Looplets = 0;  // distinct looplets assembled
  int64_t Loops = 0;     // loops built (an output facet may have several: holes, pieces)
  int64_t Errors = 0;    // looplets left without a successor, loops that could not be tessellated
  int64_t Collapsed = 0; // pieces of no area once rounded (left out, or kept to pair edges)
  int64_t Inverted = 0;  // triangles rounding turned over, kept so that the surface is closed
  int64_t PredicatesFiltered = 0, PredicatesExact = 0; // ordering along lines

  void Add(const FacetCounts& o)
  {
    this->Looplets += o.Looplets;
    this->Loops += o.Loops;
    this->Errors += o.Errors;
    this->Collapsed += o.Collapsed;
    this->Inverted += o.Inverted;
    this->PredicatesFiltered += o.PredicatesFiltered;
    this->PredicatesExact += o.PredicatesExact;
  }
};

/** Output polygons over output vertex ids, each with the input facet and orientation it keeps;
 * polygon k is Vertices[Offsets[k], Offsets[k + 1]). */
template <class Offset>
struct FacetPolygons : FacetCounts
{
  std::vector<Offset> Offsets{ 0 };
  std::vector<int32_t> Vertices;
  std::vector<int32_t> Facet;
  std::vector<uint8_t> Flipped;
};

/** All the facets' polygons (offsets past 2^31 on large results). */
using AssembledFacets = FacetPolygons<int64_t>;

/** Looplets grouped by (facet, orientation), groups in ascending order: group g is
 * Looplets[Offsets[g], Offsets[g + 1]), in any order inside (AssembleFacets sorts each). */
struct LoopletGroups
{
  std::vector<Looplet> Looplets;
  std::vector<int64_t> Offsets{ 0 };
};

/**
 * CSGFACETS (QuickCSG Fig. 7, §5.5), in parallel over the kept (facet, orientation) pairs:
 * each looplet is followed by the FIRST looplet along its outgoing direction, found by binary
 * search among the facet's looplets sorted by incoming line and position on it (no quadratic
 * scan). The loops of a facet (several pieces, holes) are then tessellated. Each group is
 * first put in canonical order and rid of duplicates, so the output does not depend on the
 * order the looplets were found in.
 */
AssembledFacets AssembleFacets(const Topology& topology, const std::vector<OutputVertex>& vertices,
  LoopletGroups& looplets, bool outputTriangles);
}

#endif
