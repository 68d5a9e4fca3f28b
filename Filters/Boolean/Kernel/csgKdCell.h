// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgKdCell_h
#define csgKdCell_h

#include "csgBooleanFunction.h"
#include "csgGeometry.h"

#include <tbb/scalable_allocator.h>

#include <cstdint>
#include <vector>

namespace csg
{
/** Facet ids of a cell. Cells come and go by the million on all threads: oneTBB's scalable
 * allocator keeps that off the global heap lock (the paper's thread-local allocations, §8). */
using FacetList = std::vector<int32_t, tbb::scalable_allocator<int32_t>>;

/** A cell of the KD exploration (QuickCSG §6): never stored beyond the branch being explored. */
struct KdCell
{
  /** The part of space the cell owns, half-open: a point p belongs to it iff lo <= p < hi on
   * every axis (infinite at the root), so every output vertex is found in exactly one leaf. */
  Box Region;
  /** Region clipped to the bounds of the facets: where the next split is chosen. */
  Box Bounds;
  /** Facets whose polygon meets the closed region, ascending (so each input's are contiguous). */
  FacetList Facets;
  /** I(c): decided bits for the inputs whose surface does not cross the cell. */
  TernaryVector Indicator;
  int Depth = 0;
  int Stalled = 0; // consecutive splits above that kept every facet

  bool Owns(const Vec3& p) const
  {
    return Region.lo.x <= p.x && p.x < Region.hi.x && Region.lo.y <= p.y && p.y < Region.hi.y &&
      Region.lo.z <= p.z && p.z < Region.hi.z;
  }
};

/** An output vertex of order 1, 2 or 3 (QuickCSG §4), named by what defines it. */
struct OutputVertex
{
  Vec3 Position; // working frame
  uint8_t Order = 0;
  // order 1: A = input point. order 2: the input edge of slot B in facet A (A is the lower of
  // the edge's two facets) crossing facet C. order 3: facets A < B < C of three inputs.
  int32_t A = -1, B = -1, C = -1;

  bool operator<(const OutputVertex& o) const
  {
    return Order != o.Order ? Order < o.Order
                            : (A != o.A ? A < o.A : (B != o.B ? B < o.B : C < o.C));
  }
  bool SameAs(const OutputVertex& o) const
  {
    return Order == o.Order && A == o.A && B == o.B && C == o.C;
  }
};

/**
 * A looplet (QuickCSG §5): the piece of an output loop through one vertex in the plane of one
 * input facet, (d_in, v, d_out | F^±). A direction is a line of that facet (the facet it shares
 * with: the neighbour across an input edge, or a facet of another input it intersects) and a
 * sign along the line's canonical direction: along an input edge from its lower point id to
 * its higher one, along a crossing n_f x n_g.
 */
struct Looplet
{
  int32_t Facet = -1;
  int32_t Vertex = -1;
  int32_t InLine = -1, OutLine = -1;
  int8_t InSign = 0, OutSign = 0;
  uint8_t Flipped = 0; // F^-: the output keeps the facet with its orientation reversed

  /** A total order (every field), SameAs's fields first: of looplets the same but for their
   * way out, which one comes first is not up to the order they were found in. */
  bool operator<(const Looplet& o) const
  {
    if (Facet != o.Facet)
      return Facet < o.Facet;
    if (Flipped != o.Flipped)
      return Flipped < o.Flipped;
    if (Vertex != o.Vertex)
      return Vertex < o.Vertex;
    if (InLine != o.InLine)
      return InLine < o.InLine;
    if (InSign != o.InSign)
      return InSign < o.InSign;
    return OutLine != o.OutLine ? OutLine < o.OutLine : OutSign < o.OutSign;
  }
  bool SameAs(const Looplet& o) const
  {
    return Facet == o.Facet && Flipped == o.Flipped && Vertex == o.Vertex && InLine == o.InLine &&
      InSign == o.InSign;
  }
};

using LoopletList = std::vector<Looplet, tbb::scalable_allocator<Looplet>>;

/** What one thread finds during the exploration. */
struct ExplorationBuffers
{
  std::vector<OutputVertex, tbb::scalable_allocator<OutputVertex>> Vertices;
  LoopletList Looplets; // Vertex indexes Vertices of the same buffer
  int64_t Nodes = 0, Leaves = 0, Pruned = 0, Copied = 0;
  int MaxDepth = 0;
  int64_t PredicatesFiltered = 0, PredicatesExact = 0;
};
}

#endif
