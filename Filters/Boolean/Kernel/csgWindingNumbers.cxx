// SPDX-License-Identifier: BSD-3-Clause
#include "csgWindingNumbers.h"

#include "csgTopologyPass.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace csg
{
namespace
{
/**
 * Whether facet f's vertical projection may meet the rectangle [x0, x0 + w] x [y0, y0 + h]:
 * false only where one of its edges has the whole rectangle strictly outside. A long thin
 * facet's bounds span many bins it does not cross (a silhouette cone's sides): left out of
 * those, it costs their queries nothing. The convex facet's corners are grid points, exact in
 * doubles; the edge functions are off by a few roundings of their terms at most.
 */
bool MayCover(const Topology& t, int32_t f, double x0, double y0, double w, double h)
{
  const double up = t.IntPlanes[f].n[2] > 0 ? 1 : -1; // counter-clockwise seen from above
  const double corners[4][2] = { { x0, y0 }, { x0 + w, y0 }, { x0, y0 + h }, { x0 + w, y0 + h } };
  for (int32_t s = t.Begin(f); s < t.End(f); ++s)
  {
    const GridPoint &a = t.GridPoints[t.FacetPoints[s]], &b = t.GridPoints[t.SlotEnd(f, s)];
    const double ax = static_cast<double>(a.x[0]), ay = static_cast<double>(a.x[1]);
    const double tx = static_cast<double>(b.x[0] - a.x[0]),
                 ty = static_cast<double>(b.x[1] - a.x[1]);
    bool outside = true;
    for (int c = 0; c < 4 && outside; ++c)
    {
      const double u = tx * (corners[c][1] - ay), v = ty * (corners[c][0] - ax);
      const double bound = (std::fabs(u) + std::fabs(v) + std::fabs(tx) + std::fabs(ty)) * 0x1p-48;
      outside = up * (u - v) < -bound; // right of the edge: outside the facet
    }
    if (outside)
    {
      return false;
    }
  }
  return true;
}
}

void WindingNumbers::Build(const Topology& t)
{
  this->PerMesh.assign(t.NumberOfMeshes, Bins());
  tbb::parallel_for(0, t.NumberOfMeshes, [&](int m) {
    Bins& bins = this->PerMesh[m];
    const int32_t first = t.MeshFacetBegin[m], end = t.MeshFacetBegin[m + 1];
    Box box;
    for (int32_t f = first; f < end; ++f)
    {
      box.Add(t.FacetBounds[f]);
    }
    // About two facets per bin.
    const int side = std::max(1, static_cast<int>(std::sqrt(0.5 * (end - first))));
    for (int i = 0; i < 2; ++i)
    {
      bins.Origin[i] = box.lo[i] - 1;
      bins.Count[i] = side;
      bins.Size[i] = std::max(1.0, (box.hi[i] + 1 - bins.Origin[i]) / side);
    }
    auto forEachBin = [&](int32_t f, auto&& visit) {
      const Box& b = t.FacetBounds[f];
      int range[2][2];
      for (int i = 0; i < 2; ++i)
      {
        for (int e = 0; e < 2; ++e)
        {
          const double at = ((e == 0 ? b.lo[i] - 1 : b.hi[i] + 1) - bins.Origin[i]) / bins.Size[i];
          range[i][e] = std::min(side - 1, std::max(0, static_cast<int>(at)));
        }
      }
      // A facet over a few bins goes in all of them: testing would cost more than it saves.
      const bool few = (range[0][1] - range[0][0] + 1) * (range[1][1] - range[1][0] + 1) <= 9;
      for (int y = range[1][0]; y <= range[1][1]; ++y)
      {
        for (int x = range[0][0]; x <= range[0][1]; ++x)
        {
          if (few ||
            MayCover(t, f, bins.Origin[0] + x * bins.Size[0] - 1,
              bins.Origin[1] + y * bins.Size[1] - 1, bins.Size[0] + 2, bins.Size[1] + 2))
          {
            visit(y * side + x);
          }
        }
      }
    };
    bins.Offsets.assign(static_cast<size_t>(side) * side + 1, 0);
    for (int32_t f = first; f < end; ++f)
    {
      if (t.IntPlanes[f].n[2] != 0) // a vertical facet is never crossed by a vertical ray
      {
        forEachBin(f, [&](int bin) { ++bins.Offsets[bin + 1]; });
      }
    }
    for (size_t k = 1; k < bins.Offsets.size(); ++k)
    {
      bins.Offsets[k] += bins.Offsets[k - 1];
    }
    bins.Facets.resize(bins.Offsets.back());
    std::vector<int32_t> fill(bins.Offsets.begin(), bins.Offsets.end() - 1);
    for (int32_t f = first; f < end; ++f)
    {
      if (t.IntPlanes[f].n[2] != 0)
      {
        forEachBin(f, [&](int bin) { bins.Facets[fill[bin]++] = f; });
      }
    }
  });
}

int WindingNumbers::At(const Topology& t, int mesh, const ImplicitPoint& x, const Vec3& approximate,
  const std::vector<int32_t>* facetShell, int32_t without) const
{
  const Bins& bins = this->PerMesh[mesh];
  int bin[2];
  for (int i = 0; i < 2; ++i)
  {
    const double at = (approximate[i] - bins.Origin[i]) / bins.Size[i];
    if (!(at >= 0 && at < bins.Count[i]))
    {
      return 0; // beyond the input's box in (x, y): no facet above or below
    }
    bin[i] = static_cast<int>(at);
  }
  const int b = bin[1] * bins.Count[0] + bin[0];
  int winding = 0;
  for (int32_t k = bins.Offsets[b]; k < bins.Offsets[b + 1]; ++k)
  {
    const int32_t f = bins.Facets[k];
    if (facetShell && (*facetShell)[f] == without)
    {
      continue;
    }
    const Box& box = t.FacetBounds[f];
    // The rounded position is within a step of the vertex: outside the box widened by one
    // step, the facet is not above or below it.
    if (approximate.x < box.lo.x - 1 || approximate.x > box.hi.x + 1 ||
      approximate.y < box.lo.y - 1 || approximate.y > box.hi.y + 1 || approximate.z > box.hi.z + 1)
    {
      continue;
    }
    const IntPlane& plane = t.IntPlanes[f];
    const int up = Sign(plane.n[2]);
    bool inside = true;
    // The vertical plane through each edge faces right of it seen from above (AxisEdgePlane
    // along z); a facet facing up contains, in projection, what is left of all its edges.
    for (int32_t s = t.Begin(f); s < t.End(f) && inside; ++s)
    {
      inside = PerturbedAxisEdgeSide(t.GridPoints[t.FacetPoints[s]], t.GridPoints[t.SlotEnd(f, s)],
                 2, mesh, x, approximate) == -up;
    }
    if (inside && PerturbedSide(plane, x) == -up)
    {
      winding += up; // leaving the solid upwards through a facet facing up
    }
  }
  return winding;
}
}
