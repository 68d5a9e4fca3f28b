// SPDX-License-Identifier: BSD-3-Clause
#include "csgVertexClassification.h"

#include "csgLooplets.h"

#include <algorithm>

namespace csg
{
namespace
{
/** Is the vertex (at `approximate`) strictly inside convex facet f (it lies on
 * f's plane)? The sides of its EdgePlanes. */
bool InsideFacetExact(const Topology& t, int32_t f, const ImplicitPoint& x, const Vec3& approximate)
{
  const IntPlane& facet = t.IntPlanes[f];
  const int axis = DominantAxis(facet);
  const bool up = facet.n[axis] > 0;
  for (int32_t s = t.Begin(f); s < t.End(f); ++s)
  {
    const GridPoint &a = t.GridPoints[t.FacetPoints[s]], &b = t.GridPoints[t.SlotEnd(f, s)];
    if (PerturbedAxisEdgeSide(up ? a : b, up ? b : a, axis, facet.Mesh, x, approximate) >= 0)
    {
      return false;
    }
  }
  return true;
}

/** Does the cell own the vertex (lo <= x < hi, perturbed)? Its rounded position,
 * within a step of it, settles the sides it is far from. */
bool OwnsExact(const KdCell& cell, const ImplicitPoint& x, const Vec3& approximate)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const double lo = cell.Region.lo[axis], hi = cell.Region.hi[axis];
    if (approximate[axis] < lo - 1 || approximate[axis] > hi + 1)
    {
      return false;
    }
    if (approximate[axis] < lo + 1 &&
      PerturbedSide(AxisPlane(axis, static_cast<int64_t>(lo)), x) < 0)
    {
      return false;
    }
    if (approximate[axis] > hi - 1 &&
      PerturbedSide(AxisPlane(axis, static_cast<int64_t>(hi)), x) > 0)
    {
      return false;
    }
  }
  return true;
}

struct Classifier
{
  const Topology& T;
  const BooleanFunction& F;
  const KdCell& Cell;
  ExplorationBuffers& Out;
  IndicatorVector Indicator;
  TernaryVector Partial; // the indicator as LocalIndicator learns it
  // Scratch kept per thread from one leaf to the next.
  std::vector<int>& Undecided;

  Classifier(
    const Topology& t, const BooleanFunction& f, const KdCell& cell, ExplorationBuffers& out)
    : T(t)
    , F(f)
    , Cell(cell)
    , Out(out)
    , Indicator(cell.Indicator.Value)
    , Undecided(ThreadScratch<int>())
  {
    this->Undecided.clear();
    for (int m = 0; m < t.NumberOfMeshes; ++m)
    {
      if (!cell.Indicator.Known.Get(m))
      {
        this->Undecided.push_back(m);
      }
    }
  }

  template <class Item>
  static std::vector<Item>& ThreadScratch()
  {
    thread_local std::vector<Item> scratch;
    return scratch;
  }

  /** The vertex being considered, exactly. */
  const ImplicitPoint* Exact = nullptr;

  /**
   * Sets the bits of the undecided inputs other than the vertex's own `inputs`, one winding
   * number at a time; false as soon as those known settle that f does not change along one of
   * the own inputs (the vertex is not kept whatever the others are: an intersection outside
   * one input), which spares the remaining winding numbers.
   */
  bool LocalIndicator(const Vec3& x, const int* inputs, int count)
  {
    TernaryVector& partial = this->Partial;
    partial.Known = this->Cell.Indicator.Known;
    partial.Value = this->Cell.Indicator.Value;
    for (const int m : this->Undecided)
    {
      if (std::find(inputs, inputs + count, m) != inputs + count)
      {
        continue;
      }
      if (!this->MayChangeAlongEach(inputs, count))
      {
        return false;
      }
      const bool inside = this->T.Winding.Inside(this->T, m, *this->Exact, x);
      this->Indicator.Set(m, inside);
      partial.Known.Set(m, true);
      partial.Value.Set(m, inside);
    }
    return true;
  }

  /** Whether, with Partial's bits, f may still change along each of the own inputs. */
  bool MayChangeAlongEach(const int* inputs, int count)
  {
    TernaryVector& partial = this->Partial;
    for (int k = 0; k < count; ++k)
    {
      partial.Known.Set(inputs[k], true);
    }
    bool may = true;
    for (int k = 0; k < count && may; ++k)
    {
      may = false;
      for (int code = 0; code < (1 << count) && !may; ++code)
      {
        if ((code >> k) & 1)
        {
          continue;
        }
        Ternary values[2];
        for (int side = 0; side < 2; ++side)
        {
          const int bits = code | (side << k);
          for (int j = 0; j < count; ++j)
          {
            partial.Value.Set(inputs[j], (bits >> j) & 1);
          }
          values[side] = this->F.EvaluateTernary(partial);
        }
        may = values[0] == Ternary::Undecided || values[1] == Ternary::Undecided ||
          values[0] != values[1];
      }
    }
    for (int k = 0; k < count; ++k)
    {
      partial.Known.Set(inputs[k], false);
    }
    return may;
  }

  /** f over the bits of own `inputs`, the others as Indicator has them (LocalFunction's table). */
  uint8_t Table(const int* inputs, int count)
  {
    uint8_t values = 0;
    for (int code = 0; code < (1 << count); ++code)
    {
      for (int k = 0; k < count; ++k)
      {
        this->Indicator.Set(inputs[k], (code >> k) & 1);
      }
      values = static_cast<uint8_t>(values | this->F.Evaluate(this->Indicator) << code);
    }
    return values;
  }

  void Keep(const OutputVertex& v, LocalFunction local)
  {
    const int32_t index = static_cast<int32_t>(this->Out.Vertices.size());
    this->Out.Vertices.push_back(v);
    if (v.Order > 1)
    {
      // The output position, the same for every vertex at the same point (an input vertex is
      // a grid point: its own).
      this->Out.Vertices.back().Position = RoundedPosition(*this->Exact);
    }
    GenerateLooplets(this->T, v, index, local, this->Out.Looplets);
  }

  /**
   * isFinal1, isFinal2 (eq. 8), isFinal3 (eq. 10) alike: near the vertex, with the other bits
   * of its indicator vector, f changes along each of its `count` own inputs somewhere (no
   * symmetry of b along any of them).
   */
  void Consider(const OutputVertex& v, const int* inputs, int count)
  {
    if (!this->LocalIndicator(v.Position, inputs, count))
    {
      return;
    }
    const uint8_t values = this->Table(inputs, count);
    for (int k = 0; k < count; ++k)
    {
      bool along = false;
      for (int code = 0; code < (1 << count) && !along; ++code)
      {
        along = !((code >> k) & 1) && ((values >> code) & 1) != ((values >> (code | (1 << k))) & 1);
      }
      if (!along)
      {
        return;
      }
    }
    this->Keep(v, LocalFunction(inputs, count, values));
  }

  void Order1(int32_t p)
  {
    const int m = this->T.PointMesh[p];
    const OutputVertex v{ this->T.Points[p], 1, p };
    const ImplicitPoint exact = ExactVertex(this->T, v);
    this->Exact = &exact;
    this->Consider(v, &m, 1);
    this->Exact = nullptr;
  }

  void Order2(const Vec3& x, int32_t owner, int32_t slot, int32_t f2, const ImplicitPoint& exact)
  {
    const int m[2] = { this->T.FacetMesh[owner], this->T.FacetMesh[f2] };
    this->Exact = &exact;
    this->Consider(OutputVertex{ x, 2, owner, slot, f2 }, m, 2);
  }

  void Order3(const Vec3& x, int32_t fa, int32_t fb, int32_t fc, const ImplicitPoint& exact)
  {
    const int m[3] = { this->T.FacetMesh[fa], this->T.FacetMesh[fb], this->T.FacetMesh[fc] };
    this->Exact = &exact;
    this->Consider(OutputVertex{ x, 3, fa, fb, fc }, m, 3);
  }
};

/** Points of the cell's facets that the cell owns, each once. */
void OwnedPoints(const Topology& t, const KdCell& cell, std::vector<int32_t>& points)
{
  points.clear();
  for (int32_t f : cell.Facets)
  {
    for (int32_t s = t.Begin(f); s < t.End(f); ++s)
    {
      if (cell.Owns(t.Points[t.FacetPoints[s]]))
      {
        points.push_back(t.FacetPoints[s]);
      }
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
}

bool Straddles(const Topology& t, int32_t f, int32_t by)
{
  bool below = false, above = false;
  for (int32_t s = t.Begin(f); s < t.End(f) && !(below && above); ++s)
  {
    (PerturbedSide(t.IntPlanes[by], t.GridPoints[t.FacetPoints[s]], t.FacetMesh[f]) < 0 ? below
                                                                                        : above) =
      true;
  }
  return below && above;
}

/**
 * Which facets of a leaf may cut which: bit j of row i is set when leaf facets i and j belong
 * to different inputs, their bounds overlap, and facet j has corners on both sides of facet
 * i's plane. Order 2 walks one row per crossed facet and order 3 intersects two rows, so each
 * side test runs once per pair instead of once per candidate.
 */
class CrossingTable
{
public:
  void Build(const Topology& t, const FacetList& facets)
  {
    const size_t n = facets.size();
    this->Words = (n + 63) / 64;
    this->Bits.assign(n * this->Words, 0);
    this->Runs.resize(n);
    for (size_t i = 0, begin = 0, end = 0; i < n; ++i)
    {
      const int32_t fi = facets[i];
      // The facets are ascending, so each input's facets are a contiguous run [begin, end).
      if (i == end)
      {
        begin = i;
        while (end < n && t.FacetMesh[facets[end]] == t.FacetMesh[fi])
        {
          ++end;
        }
      }
      this->Runs[i] = static_cast<uint32_t>(begin);
      for (size_t j = end; j < n; ++j)
      {
        const int32_t fj = facets[j];
        if (!t.FacetBounds[fi].Overlaps(t.FacetBounds[fj]))
        {
          continue;
        }
        if (Straddles(t, fj, fi))
        {
          this->Set(i, j);
        }
        if (Straddles(t, fi, fj))
        {
          this->Set(j, i);
        }
      }
    }
  }

  bool Get(size_t i, size_t j) const { return (this->Row(i)[j >> 6] >> (j & 63)) & 1; }

  /** Where the run of facet i's input starts among the leaf facets. */
  size_t RunBegin(size_t i) const { return this->Runs[i]; }

  /** Calls visit(k) for each k > after set in row i and, with `other` >= 0, in row `other`. */
  template <class Visit>
  void ForEach(size_t i, std::ptrdiff_t other, std::ptrdiff_t after, Visit&& visit) const
  {
    const uint64_t* a = this->Row(i);
    const uint64_t* b = other >= 0 ? this->Row(static_cast<size_t>(other)) : a;
    const size_t first = static_cast<size_t>(after + 1);
    for (size_t w = first >> 6; w < this->Words; ++w)
    {
      uint64_t bits = a[w] & b[w];
      if (w == first >> 6)
      {
        bits &= ~uint64_t(0) << (first & 63);
      }
      for (; bits; bits &= bits - 1)
      {
        visit(w * 64 + static_cast<size_t>(__builtin_ctzll(bits)));
      }
    }
  }

private:
  size_t Words = 0;
  std::vector<uint64_t> Bits;
  std::vector<uint32_t> Runs;

  const uint64_t* Row(size_t i) const { return this->Bits.data() + i * this->Words; }
  void Set(size_t i, size_t j)
  {
    this->Bits[i * this->Words + (j >> 6)] |= uint64_t(1) << (j & 63);
  }
};
}

ImplicitPoint ExactVertex(const Topology& t, const OutputVertex& v)
{
  ImplicitPoint x;
  x.Order = v.Order;
  if (v.Order == 1)
  {
    x.Mesh = t.PointMesh[v.A];
    x.P = t.GridPoints[v.A];
    return x;
  }
  if (v.Order == 2)
  {
    const int32_t a = t.FacetPoints[v.B], b = t.SlotEnd(v.A, v.B);
    x.Mesh = t.FacetMesh[v.A];
    x.P = t.GridPoints[std::min(a, b)];
    x.Q = t.GridPoints[std::max(a, b)];
    x.Planes[0] = &t.IntPlanes[v.C];
  }
  else
  {
    x.Planes[0] = &t.IntPlanes[v.A];
    x.Planes[1] = &t.IntPlanes[v.B];
    x.Planes[2] = &t.IntPlanes[v.C];
  }
  Prepare(x);
  return x;
}

void ClipFacet(const Topology& t, int32_t f, const Box& box, std::vector<Vec3>& polygon)
{
  // Two buffers written by index and never shrunk (clipping runs in the hottest loop of SPLIT):
  // a pass emits at most two corners per corner it reads.
  thread_local std::vector<Vec3> buffers[2];
  std::vector<Vec3>* from = &buffers[0];
  std::vector<Vec3>* to = &buffers[1];
  size_t count = static_cast<size_t>(t.Size(f));
  from->resize(std::max(from->size(), count));
  for (size_t k = 0; k < count; ++k)
  {
    (*from)[k] = t.Points[t.FacetPoints[t.Begin(f) + k]];
  }
  const Box& b = t.FacetBounds[f];
  for (int axis = 0; axis < 3 && count > 0; ++axis)
  {
    for (int side = 0; side < 2 && count > 0; ++side)
    {
      // Only the sides of the box that the facet's bounds cross can cut it.
      const double bound = side == 0 ? box.lo[axis] : box.hi[axis];
      if (side == 0 ? bound <= b.lo[axis] : bound >= b.hi[axis])
      {
        continue;
      }
      // Sutherland-Hodgman against one side: keep the part with sign * (p - bound) >= 0.
      const double sign = side == 0 ? 1.0 : -1.0;
      to->resize(std::max(to->size(), 2 * count));
      size_t kept = 0;
      const Vec3* p = &(*from)[count - 1];
      double dp = sign * ((*p)[axis] - bound);
      for (size_t k = 0; k < count; ++k)
      {
        const Vec3& q = (*from)[k];
        const double dq = sign * (q[axis] - bound);
        if ((dp >= 0) != (dq >= 0))
        {
          Vec3& r = (*to)[kept++];
          r = *p + (dp / (dp - dq)) * (q - *p);
          r[axis] = bound;
        }
        if (dq >= 0)
        {
          (*to)[kept++] = q;
        }
        p = &q;
        dp = dq;
      }
      std::swap(from, to);
      count = kept;
    }
  }
  polygon.assign(from->begin(), from->begin() + count);
}

void CopyVertices(
  const Topology& t, const BooleanFunction& f, const KdCell& cell, ExplorationBuffers& out)
{
  Classifier classifier(t, f, cell, out);
  const int m = classifier.Undecided.front();
  const uint8_t values = classifier.Table(&m, 1);
  thread_local std::vector<int32_t> points; // scratch: one leaf after another
  OwnedPoints(t, cell, points);
  for (int32_t p : points)
  {
    classifier.Keep(OutputVertex{ t.Points[p], 1, p }, LocalFunction(&m, 1, values));
  }
}

void CsgVertices(
  const Topology& t, const BooleanFunction& f, const KdCell& cell, ExplorationBuffers& out)
{
  Classifier classifier(t, f, cell, out);
  const FacetList& facets = cell.Facets;

  // Order 1: input vertices.
  thread_local std::vector<int32_t> points; // scratch: one leaf after another
  OwnedPoints(t, cell, points);
  for (int32_t p : points)
  {
    classifier.Order1(p);
  }

  thread_local CrossingTable crossing; // scratch: one leaf after another
  crossing.Build(t, facets);

  // Order 2: input edges crossing facets of other inputs. A facet f1 of the edge can only meet
  // f2 where each straddles the other's plane (crossings both ways); an edge is taken from
  // the lower of its two facets that pass that test in the cell.
  for (size_t i = 0; i < facets.size(); ++i)
  {
    const int32_t f2 = facets[i];
    auto crosses = [&](size_t k) { return crossing.Get(i, k) && crossing.Get(k, i); };
    crossing.ForEach(i, -1, -1, [&](size_t j) {
      if (!crossing.Get(j, i))
      {
        return;
      }
      const int32_t f1 = facets[j], begin = t.Begin(f1), end = t.End(f1);
      // Each corner's side of f2's plane once, carried along the edges around f1 (perturbed
      // signs, never 0).
      auto sideOf = [&](int32_t point) {
        return PerturbedSide(t.IntPlanes[f2], t.GridPoints[point], t.PointMesh[point]);
      };
      int32_t a = t.FacetPoints[begin];
      const int first = sideOf(a);
      int sa = first;
      for (int32_t slot = begin; slot < end; ++slot)
      {
        const int32_t b = slot + 1 < end ? t.FacetPoints[slot + 1] : t.FacetPoints[begin];
        const int sb = slot + 1 < end ? sideOf(b) : first;
        const int32_t from = a;
        const int sFrom = sa;
        a = b;
        sa = sb;
        if ((sFrom < 0) == (sb < 0))
        {
          continue;
        }
        const int32_t lo = std::min(from, b), hi = std::max(from, b);
        // The cheap tests first. The edge is taken from the lower of its facets that cross
        // f2 in the cell; f3 is of f1's input: if in the cell, among the facets just below f1.
        const int32_t f3 = t.FacetNeighbors[slot];
        if (f3 < f1)
        {
          const auto below = facets.begin() + crossing.RunBegin(j);
          const auto at = std::lower_bound(below, facets.begin() + j, f3);
          if (at != facets.begin() + j && *at == f3 &&
            crosses(static_cast<size_t>(at - facets.begin())))
          {
            continue;
          }
        }
        // Most crossings of f2's plane are outside the cell: the crossing's bounds (the
        // edge's, f2's and the cell's) reject most before it is computed.
        Box bounds;
        bounds.Add(t.Points[lo]);
        bounds.Add(t.Points[hi]);
        if (bounds.Intersection(t.FacetBounds[f2]).Intersection(cell.Region).Empty())
        {
          continue;
        }
        const ImplicitPoint exact = ExactVertex(t, OutputVertex{ Vec3(), 2, f1, slot, f2 });
        const Vec3 x = ApproximatePosition(exact);
        if (!OwnsExact(cell, exact, x) || !InsideFacetExact(t, f2, exact, x))
        {
          continue;
        }
        const int32_t owner = std::min(f1, f3);
        classifier.Order2(x, owner, owner == f1 ? slot : t.EdgeSlot(f3, f1), f2, exact);
      }
    });
  }

  // Order 3: three facets of three inputs, each cutting the planes of the other two.
  for (size_t i = 0; i < facets.size(); ++i)
  {
    crossing.ForEach(i, -1, static_cast<std::ptrdiff_t>(i), [&](size_t j) {
      if (!crossing.Get(j, i))
      {
        return;
      }
      const int32_t fa = facets[i], fb = facets[j];
      const auto after = static_cast<std::ptrdiff_t>(j);
      crossing.ForEach(i, after, after, [&](size_t k) {
        const int32_t fc = facets[k];
        // The vertex would be in the three facets' bounds and the cell's.
        if (t.FacetBounds[fa]
              .Intersection(t.FacetBounds[fb])
              .Intersection(t.FacetBounds[fc])
              .Intersection(cell.Region)
              .Empty() ||
          !MeetInPoint(t.IntPlanes[fa], t.IntPlanes[fb], t.IntPlanes[fc]))
        {
          return;
        }
        const ImplicitPoint exact = ExactVertex(t, OutputVertex{ Vec3(), 3, fa, fb, fc });
        if (CertainlyOutside(exact, cell.Region))
        {
          return;
        }
        const Vec3 x = ApproximatePosition(exact);
        if (OwnsExact(cell, exact, x) && InsideFacetExact(t, fa, exact, x) &&
          InsideFacetExact(t, fb, exact, x) && InsideFacetExact(t, fc, exact, x))
        {
          classifier.Order3(x, fa, fb, fc, exact);
        }
      });
    });
  }
}
}
