// SPDX-License-Identifier: BSD-3-Clause
#include "csgKdExploration.h"

#include "csgVertexClassification.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <cmath>
#include <limits>

namespace csg
{
namespace
{
enum class Side : uint8_t
{
  None = 0,
  Low = 1,
  High = 2,
  Both = 3
};

/** How far, in grid steps, a clipped polygon may be off (its round-off is below
 * 2^-10 steps for coordinates below 2^40), so that a facet is never left out of a child it
 * meets: keeping one too many only costs a few tests. */
constexpr double ClipSlack = 1.0;

/**
 * Which children of the split (axis, s) facet f meets, within the parent's closed region. The
 * bounds are exact (grid points) and the symbolic perturbation moves every input towards +x,
 * +y, +z, so a facet whose corners are all at or above s is above it, and the polygon test
 * below errs towards both.
 */
Side Classify(
  const Topology& t, int32_t f, const Box& region, int axis, double s, std::vector<Vec3>& polygon)
{
  const Box& b = t.FacetBounds[f];
  if (b.hi[axis] < s)
  {
    return Side::Low;
  }
  if (b.lo[axis] >= s)
  {
    return Side::High;
  }
  // The bounding box straddles the plane. A facet inside the region is in both children; a
  // larger one is decided on its polygon cropped to the cell (Fig. 8).
  if (region.Contains(b))
  {
    return Side::Both;
  }
  // Corners inside the region survive the cropping unchanged: one on each side decides.
  int corners = 0;
  for (int32_t k = t.Begin(f); k < t.End(f) && corners != 3; ++k)
  {
    const Vec3& p = t.Points[t.FacetPoints[k]];
    if (region.Contains(p))
    {
      corners |= p[axis] < s ? 1 : 2;
    }
  }
  if (corners == 3)
  {
    return Side::Both;
  }
  ClipFacet(t, f, region, polygon);
  if (polygon.empty())
  {
    return Side::Both;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& p : polygon)
  {
    lo = std::min(lo, p[axis]);
    hi = std::max(hi, p[axis]);
  }
  return static_cast<Side>((lo < s + ClipSlack ? 1 : 0) | (hi >= s - ClipSlack ? 2 : 0));
}

class Exploration
{
public:
  Exploration(const Topology& t, const BooleanFunction& f, const KdExplorationOptions& options,
    std::atomic<int64_t>& processed, const std::atomic<bool>& abort)
    : T(t)
    , F(f)
    , Options(options)
    , Processed(processed)
    , Abort(abort)
  {
  }

  void Explore(KdCell& cell)
  {
    if (this->Abort.load(std::memory_order_relaxed))
    {
      return;
    }
    ExplorationBuffers& out = this->Buffers.local();
    ++out.Nodes;
    out.MaxDepth = std::max(out.MaxDepth, cell.Depth);
    const int64_t size = static_cast<int64_t>(cell.Facets.size());
    const int undecided = this->CountUndecided(cell);
    if (size == 0 || undecided == 0 ||
      this->F.EvaluateTernary(cell.Indicator) != Ternary::Undecided)
    {
      ++out.Pruned; // completely inside or outside the result
    }
    else if (undecided == 1)
    {
      // Only one input crosses the cell: its facets are output as they are, or not at all.
      const int m = this->T.FacetMesh[cell.Facets.front()];
      IndicatorVector bits = cell.Indicator.Value;
      bits.Set(m, false);
      const bool b0 = this->F.Evaluate(bits);
      bits.Set(m, true);
      if (b0 != this->F.Evaluate(bits))
      {
        ++out.Copied;
        CountPredicates(out.PredicatesFiltered, out.PredicatesExact,
          [&] { CopyVertices(this->T, this->F, cell, out); });
      }
      else
      {
        ++out.Pruned;
      }
    }
    else if (size <= this->Options.LeafSize || cell.Depth >= this->Options.MaxDepth)
    {
      ++out.Leaves;
      CountPredicates(out.PredicatesFiltered, out.PredicatesExact,
        [&] { CsgVertices(this->T, this->F, cell, out); });
    }
    else
    {
      KdCell children[2];
      this->Split(cell, children, out);
      cell.Facets = FacetList(); // only the branch being explored is kept in memory
      for (KdCell& child : children)
      {
        // Splits that separate nothing: long facets spanning the cell along the split axis (the
        // next split, across another axis, may separate them), or facets fanning out of one
        // point (no split ever does). A few in a row end the descent.
        child.Stalled = static_cast<int64_t>(child.Facets.size()) >= size ? cell.Stalled + 1 : 0;
        if (child.Stalled >= this->Options.MaxStalledSplits)
        {
          child.Depth = this->Options.MaxDepth;
        }
      }
      if (size >= this->Options.ParallelThreshold)
      {
        tbb::parallel_invoke(
          [&] { this->Explore(children[0]); }, [&] { this->Explore(children[1]); });
      }
      else
      {
        this->Explore(children[0]);
        this->Explore(children[1]);
      }
      return;
    }
    this->Processed.fetch_add(size, std::memory_order_relaxed);
  }

  std::vector<ExplorationBuffers> TakeBuffers()
  {
    std::vector<ExplorationBuffers> all;
    for (ExplorationBuffers& b : this->Buffers)
    {
      all.push_back(std::move(b));
    }
    return all;
  }

private:
  int CountUndecided(const KdCell& cell) const
  {
    int count = 0;
    for (int m = 0; m < this->T.NumberOfMeshes; ++m)
    {
      count += !cell.Indicator.Known.Get(m);
    }
    return count;
  }

  /** SPLIT and ISINSIDE: one pass over the facets fills both children and their bounds. */
  void Split(const KdCell& cell, KdCell children[2], ExplorationBuffers& out)
  {
    int axis = 0;
    const Vec3 extent = cell.Bounds.hi - cell.Bounds.lo;
    if (extent.y > extent[axis])
      axis = 1;
    if (extent.z > extent[axis])
      axis = 2;
    // Splits on the grid, so that they are planes of the exact geometry.
    const double s = std::floor(0.5 * (cell.Bounds.lo[axis] + cell.Bounds.hi[axis]));
    for (int c = 0; c < 2; ++c)
    {
      children[c].Region = cell.Region;
      children[c].Depth = cell.Depth + 1;
      children[c].Indicator = cell.Indicator;
    }
    children[0].Region.hi[axis] = s;
    children[1].Region.lo[axis] = s;

    const size_t count = cell.Facets.size();
    std::vector<uint8_t, tbb::scalable_allocator<uint8_t>> sides(count);
    if (static_cast<int64_t>(count) >= this->Options.ParallelSplitSize)
    {
      // Top levels: too few tasks exist yet, so the split pass itself runs in parallel.
      tbb::parallel_for(
        tbb::blocked_range<size_t>(0, count, 4096), [&](const tbb::blocked_range<size_t>& r) {
          thread_local std::vector<Vec3> polygon;
          for (size_t k = r.begin(); k < r.end(); ++k)
          {
            sides[k] = static_cast<uint8_t>(
              Classify(this->T, cell.Facets[k], cell.Region, axis, s, polygon));
          }
        });
    }
    else
    {
      thread_local std::vector<Vec3> polygon; // scratch: one split after another
      for (size_t k = 0; k < count; ++k)
      {
        sides[k] =
          static_cast<uint8_t>(Classify(this->T, cell.Facets[k], cell.Region, axis, s, polygon));
      }
    }
    Box facetBounds[2];
    size_t sizes[2] = { 0, 0 };
    for (size_t k = 0; k < count; ++k)
    {
      sizes[0] += sides[k] & 1;
      sizes[1] += sides[k] >> 1;
    }
    children[0].Facets.reserve(sizes[0]);
    children[1].Facets.reserve(sizes[1]);
    for (size_t k = 0; k < count; ++k)
    {
      const int32_t f = cell.Facets[k];
      for (int c = 0; c < 2; ++c)
      {
        if (sides[k] & (1 << c))
        {
          children[c].Facets.push_back(f);
          facetBounds[c].Add(this->T.FacetBounds[f]);
        }
      }
    }
    // The probes below wait on no other task, so their predicates are this cell's.
    CountPredicates(out.PredicatesFiltered, out.PredicatesExact, [&] {
      for (int c = 0; c < 2; ++c)
      {
        KdCell& child = children[c];
        child.Bounds = child.Region.Intersection(facetBounds[c]);
        if (child.Facets.empty())
        {
          continue; // no surface at all: pruned whatever its indicator
        }
        // Inputs that left the cell are decided (ISINSIDE) by the winding number at a grid
        // point of the child.
        const Vec3 probe = child.Bounds.Center();
        ImplicitPoint exactProbe;
        Vec3 gridProbe;
        for (int i = 0; i < 3; ++i)
        {
          double at = std::floor(probe[i]);
          at = std::min(std::max(at, child.Region.lo[i]), child.Region.hi[i] - 1);
          gridProbe[i] = at;
          exactProbe.P.x[i] = static_cast<int64_t>(at);
        }
        size_t k = 0;
        for (int m = 0; m < this->T.NumberOfMeshes; ++m)
        {
          if (cell.Indicator.Known.Get(m))
          {
            continue;
          }
          while (k < child.Facets.size() && child.Facets[k] < this->T.MeshFacetBegin[m])
          {
            ++k;
          }
          const bool active =
            k < child.Facets.size() && child.Facets[k] < this->T.MeshFacetBegin[m + 1];
          if (!active)
          {
            child.Indicator.Known.Set(m, true);
            child.Indicator.Value.Set(m, this->T.Winding.Inside(this->T, m, exactProbe, gridProbe));
          }
        }
      }
    });
  }

  const Topology& T;
  const BooleanFunction& F;
  const KdExplorationOptions& Options;
  std::atomic<int64_t>& Processed;
  const std::atomic<bool>& Abort;
  tbb::enumerable_thread_specific<ExplorationBuffers> Buffers;
};
}

std::vector<ExplorationBuffers> ExploreKd(const Topology& topology, const BooleanFunction& f,
  const KdExplorationOptions& options, std::atomic<int64_t>& processedFacets,
  const std::atomic<bool>& abort)
{
  KdCell root;
  const double infinity = std::numeric_limits<double>::infinity();
  root.Region.lo = Vec3(-infinity, -infinity, -infinity);
  root.Region.hi = Vec3(infinity, infinity, infinity);
  root.Bounds = topology.Bounds;
  root.Indicator = TernaryVector(topology.NumberOfMeshes);
  root.Facets.resize(topology.GetNumberOfFacets());
  for (int32_t k = 0; k < topology.GetNumberOfFacets(); ++k)
  {
    root.Facets[k] = k;
  }
  Exploration exploration(topology, f, options, processedFacets, abort);
  exploration.Explore(root);
  return exploration.TakeBuffers();
}
}
