// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgCoincidentSheets_h
#define csgCoincidentSheets_h

#include "csgFacetAssembly.h"
#include "csgKdCell.h"
#include "csgTopologyPass.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace csg
{
/** Output polygons over input-frame points, each with the input facet it lies on. */
struct OutputPolygons
{
  std::vector<double> Points;
  std::vector<int64_t> Offsets{ 0 };
  std::vector<int64_t> Ids;
  std::vector<int32_t> Facet;
  std::vector<uint8_t> Flipped;

  /** Appends a polygon of `count` corners. */
  void Add(const int64_t* ids, size_t count, int32_t facet, uint8_t flipped)
  {
    Ids.insert(Ids.end(), ids, ids + count);
    Offsets.push_back(static_cast<int64_t>(Ids.size()));
    Facet.push_back(facet);
    Flipped.push_back(flipped);
  }
  /** Appends polygon `k` of `other`, whose point ids are this one's. */
  void AddFrom(const OutputPolygons& other, size_t k)
  {
    Add(&other.Ids[other.Offsets[k]], static_cast<size_t>(other.Offsets[k + 1] - other.Offsets[k]),
      other.Facet[k], other.Flipped[k]);
  }
};

/** The output vertex that output point `id` is (its definition and position). */
using OutputVertexOf = std::function<const OutputVertex&(int64_t id)>;

/**
 * Coplanar facets of different inputs (CAD models: a pocket flush with a face) leave two
 * coincident sheets of opposite orientation where the regularized result has none (a
 * zero-thickness skin or gap: the perturbation at epsilon = 0). In each plane shared by
 * output facets of several inputs, the region's winding number decides: positive area stays
 * as kept facets, negative area as flipped ones, and where the sheets cancel nothing remains.
 * The sheets' edges are first split where they meet (SplitSheetCrossings); a plane whose
 * loops still cannot be triangulated without a new point is left as it was. With `triangles`,
 * polygons the splits gave more corners are triangulated again (where only a fan can, its
 * triangles without area or turned over are added to `counts`). Returns whether anything
 * changed.
 */
bool CancelCoincidentSheets(const Topology& topology, OutputPolygons& polygons,
  const OutputVertexOf& vertexOf, bool triangles, FacetCounts& counts);
}

#endif
