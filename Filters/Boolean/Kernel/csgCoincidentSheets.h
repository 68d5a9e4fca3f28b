// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgCoincidentSheets_h
#define csgCoincidentSheets_h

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

/** Exact mode: the output vertex that output point `id` is (its definition and position). */
using OutputVertexOf = std::function<const OutputVertex&(int64_t id)>;

/**
 * Coplanar facets of different inputs (CAD models: a pocket flush with a face) leave two
 * coincident sheets of opposite orientation where the regularized result has none (a
 * zero-thickness skin or gap: the jitter reverted, or the perturbation at epsilon = 0). In each
 * plane shared by output facets of several inputs, the region's winding number decides:
 * positive area stays as kept facets, negative area as flipped ones, and where the sheets
 * cancel nothing remains. Exact mode (`vertexOf` given): the sheets' edges are first split
 * where they meet (SplitSheetCrossings), and an overlay that would still need a new point
 * leaves its plane as it was. Returns whether anything changed.
 */
bool CancelCoincidentSheets(
  const Topology& topology, OutputPolygons& polygons, const OutputVertexOf& vertexOf = {});

/**
 * Zero-area polygons left where a sliver collapsed, reaching out to a point that no polygon
 * with area uses (a fold of the flattened sliver, not a T-junction closure), are removed,
 * repeatedly. `tinyArea` is what counts as no area.
 */
void DropDanglingSlivers(OutputPolygons& polygons, double tinyArea);

/** Every polygon of zero area (`tinyArea` or less). */
void DropFlatPolygons(OutputPolygons& polygons, double tinyArea);

/** One flag per point, set on the points of polygons of zero area; empty when there are none. */
std::vector<uint8_t> FlatPolygonPoints(const OutputPolygons& polygons, double tinyArea);

/** Directed edges walked more often than their reverse (0 where the surface is closed). */
int64_t CountUnmatchedEdges(const OutputPolygons& polygons);

/**
 * Zero-area polygons each edge of which is walked more often than its reverse: a fin along
 * one line that T-junction closing left over where the line's other polygons match already.
 */
void DropExcessSlivers(OutputPolygons& polygons, double tinyArea);

/**
 * T-junctions the jitter leaves where an edge of one input lies in a facet of another (the
 * equators of two spheres on one axis: an input edge crosses the other's plane at an
 * arbitrary point, which one facet along the edge has and the other lacks): an edge walked
 * more often one way than the other, with a chain of such edges back along it through points
 * within `tolerance` of it, gets those points. An edge left without such a chain (two
 * T-junctions interlocked on one line, each edge lacking the other's end) gets the end points
 * of such edges that lie within `onEdge` of it. Triangles that do are tessellated again.
 * Returns the number of edges split.
 */
int64_t CloseTJunctions(OutputPolygons& polygons, double tolerance, double onEdge);
}

#endif
