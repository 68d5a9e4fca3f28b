// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgWindingNumbers_h
#define csgWindingNumbers_h

#include "csgExactPredicates.h"

#include <cstdint>
#include <vector>

namespace csg
{
struct Topology;

/**
 * ISINSIDE, exactly (the exact kernel's replacement for QuickCSG's local ray shooting, §6.4):
 * the winding number of an input at a vertex is the sum, over the input's facets above the
 * vertex whose vertical projection contains it, of the sign of their normal's z. Every test
 * is the perturbed side of the vertex against a facet's plane or against the vertical plane
 * through one of its edges, so the answer is exact and never degenerate. An input is inside
 * where its winding number is positive; csgInputShells makes its surface bound exactly that
 * region (shells that bound nothing left out, inputs crossing themselves refused).
 *
 * Each input's non-vertical facets are binned on a uniform grid over its box in (x, y), each
 * in every bin its box meets (widened by one step, so a vertex's rounded position always
 * finds its bin); a query walks one bin.
 */
class WindingNumbers
{
public:
  void Build(const Topology& topology);

  /** The winding number of input `mesh` at `x`, whose rounded position (grid steps) is
   * `approximate`; with `facetShell`, the facets of shell `without` left out. */
  int At(const Topology& topology, int mesh, const ImplicitPoint& x, const Vec3& approximate,
    const std::vector<int32_t>* facetShell = nullptr, int32_t without = -1) const;

  /** Inside by the positive rule. */
  bool Inside(
    const Topology& topology, int mesh, const ImplicitPoint& x, const Vec3& approximate) const
  {
    return this->At(topology, mesh, x, approximate) > 0;
  }

private:
  struct Bins
  {
    double Origin[2] = { 0, 0 };
    double Size[2] = { 1, 1 };
    int Count[2] = { 0, 0 };
    std::vector<int32_t> Offsets; // per bin, into Facets
    std::vector<int32_t> Facets;
  };
  std::vector<Bins> PerMesh;
};
}

#endif
