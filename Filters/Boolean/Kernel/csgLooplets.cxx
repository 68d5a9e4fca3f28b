// SPDX-License-Identifier: BSD-3-Clause
#include "csgLooplets.h"

#include <cmath>

namespace csg
{
namespace
{
struct Ray
{
  Vec3 Direction;
  int32_t Line;
  int8_t Sign; // along LineDirection(facet, Line)
};

/**
 * A direction strictly inside the sector swept counter-clockwise (around unit `n`) from `from`
 * to `to`; the whole turn when they coincide. With `to` at angle a in (0, 2 pi] from `from`,
 * the half-angle formulas give the bisector without trigonometry: along (sin a, 1 - cos a),
 * or along -+(1 + cos a, sin a) near a whole turn, where the first one vanishes.
 */
Vec3 SectorMiddle(const Vec3& n, const Vec3& from, const Vec3& to)
{
  const Vec3 u = Normalized(from - Dot(from, n) * n);
  const Vec3 v = Cross(n, u);
  const double x = Dot(to, u), y = Dot(to, v), r = std::sqrt(x * x + y * y);
  if (x < 0)
  {
    return y * u + (r - x) * v;
  }
  if (y == 0)
  {
    return -u; // the whole turn
  }
  const double sign = y > 0 ? 1.0 : -1.0;
  return (sign * (r + x)) * u + (sign * y) * v;
}

/** Ray along the edge of `slot` of facet `f` from `from` toward point `toward`. */
Ray EdgeRay(const Topology& t, int32_t slot, int32_t from, int32_t toward)
{
  return { t.Points[toward] - t.Points[from], t.FacetNeighbors[slot], int8_t(toward > from ? 1 : -1) };
}

/** Ray along the intersection of facet f with facet g, pointing to the side where `side` > 0. */
Ray CrossingRay(const Topology& t, int32_t f, int32_t g, const Vec3& side)
{
  const Vec3 c = Cross(t.Planes[f].n, t.Planes[g].n);
  return Dot(c, side) > 0 ? Ray{ c, g, 1 } : Ray{ -c, g, -1 };
}

/**
 * Emits the looplets of facet `f` at the vertex from its rays in counter-clockwise order.
 * `cyclic`: the vertex is inside the facet and the rays go all around; otherwise the sectors
 * run from rays[0] to rays.back() and the rest is outside the facet. `classify(middle)` sets the
 * bits of the vertex's other inputs for a point in direction middle(), a sector's middle that
 * is only computed where some input's side depends on it.
 */
template <class Classify>
void EmitFacetLooplets(const Topology& t, int32_t f, const Ray* rays, int count, bool cyclic,
  LocalFunction& fn, Classify&& classify, int32_t vertexIndex,
  LoopletList& out)
{
  const int mesh = t.FacetMesh[f];
  const int sectors = cyclic ? count : count - 1;
  int8_t state[4]; // +1 kept as F^+, -1 kept as F^-, 0 not on the output surface
  for (int s = 0; s < sectors; ++s)
  {
    classify([&] {
      return SectorMiddle(t.Planes[f].n, rays[s].Direction, rays[(s + 1) % count].Direction);
    });
    fn.Set(mesh, false);
    const bool above = fn.Evaluate();
    fn.Set(mesh, true);
    const bool below = fn.Evaluate();
    state[s] = (!above && below) ? 1 : ((above && !below) ? -1 : 0);
  }
  for (int8_t orientation : { int8_t(1), int8_t(-1) })
  {
    int first = 0;
    if (cyclic)
    {
      // Start the scan after a sector that is not kept; a facet kept all around has no corner.
      while (first < sectors && state[first] == orientation)
      {
        ++first;
      }
      if (first == sectors)
      {
        continue;
      }
      ++first;
    }
    for (int k = 0; k < sectors;)
    {
      const int s = (first + k) % sectors;
      if (state[s] != orientation)
      {
        ++k;
        continue;
      }
      int run = 1;
      while (k + run < sectors && state[(first + k + run) % sectors] == orientation)
      {
        ++run;
      }
      const Ray& start = rays[s];
      const Ray& end = rays[(s + run) % count];
      // F^+ loops turn counter-clockwise: in along the run's last ray, out along its first.
      const Ray& in = orientation > 0 ? end : start;
      const Ray& outRay = orientation > 0 ? start : end;
      Looplet l;
      l.Facet = f;
      l.Vertex = vertexIndex;
      l.InLine = in.Line;
      l.InSign = int8_t(-in.Sign);
      l.OutLine = outRay.Line;
      l.OutSign = outRay.Sign;
      l.Flipped = orientation < 0;
      out.push_back(l);
      k += run;
    }
  }
}

void SortCounterClockwise(const Vec3& n, Ray* rays, int count)
{
  double angle[4];
  const Vec3 u = Normalized(rays[0].Direction - Dot(rays[0].Direction, n) * n);
  const Vec3 v = Cross(n, u);
  for (int k = 0; k < count; ++k)
  {
    angle[k] = std::atan2(Dot(rays[k].Direction, v), Dot(rays[k].Direction, u));
    if (angle[k] < 0)
    {
      angle[k] += 6.283185307179586;
    }
  }
  angle[0] = 0;
  for (int i = 1; i < count; ++i)
  {
    for (int j = i; j > 0 && angle[j] < angle[j - 1]; --j)
    {
      std::swap(angle[j], angle[j - 1]);
      std::swap(rays[j], rays[j - 1]);
    }
  }
}
}

Vec3 LineDirection(const Topology& t, int32_t f, int32_t g)
{
  if (t.FacetMesh[f] == t.FacetMesh[g])
  {
    const int32_t slot = t.EdgeSlot(f, g);
    const int32_t a = t.FacetPoints[slot], b = t.SlotEnd(f, slot);
    return a < b ? t.Points[b] - t.Points[a] : t.Points[a] - t.Points[b];
  }
  return Cross(t.Planes[f].n, t.Planes[g].n);
}

void GenerateLooplets(const Topology& t, const OutputVertex& v, int32_t vertexIndex,
  LocalFunction& fn, LoopletList& out)
{
  if (v.Order == 1)
  {
    // Each facet around an input vertex is kept whole near it: one sector between its edges.
    const int32_t p = v.A;
    for (int32_t k = t.PointFacetOffsets[p]; k < t.PointFacetOffsets[p + 1]; ++k)
    {
      const int32_t f = t.PointFacets[k];
      int32_t slot = t.Begin(f);
      while (t.FacetPoints[slot] != p)
      {
        ++slot;
      }
      const int32_t prevSlot = slot > t.Begin(f) ? slot - 1 : t.End(f) - 1;
      const Ray rays[2] = { EdgeRay(t, slot, p, t.SlotEnd(f, slot)),
        EdgeRay(t, prevSlot, p, t.FacetPoints[prevSlot]) };
      EmitFacetLooplets(t, f, rays, 2, false, fn, [](auto) {}, vertexIndex, out);
    }
    return;
  }

  if (v.Order == 2)
  {
    const int32_t f1 = v.A, slot = v.B, f2 = v.C;
    const int32_t f3 = t.FacetNeighbors[slot];
    const int32_t a = t.FacetPoints[slot], b = t.SlotEnd(f1, slot);
    const int edgeMesh = t.FacetMesh[f1], facetMesh = t.FacetMesh[f2];
    const Vec3 ab = t.Points[b] - t.Points[a];
    const Vec3 &n1 = t.Planes[f1].n, &n2 = t.Planes[f2].n, &n3 = t.Planes[f3].n;
    const Vec3 into1 = Cross(n1, ab), into3 = Cross(n3, -ab); // into each facet, off the edge
    const bool convex = Dot(Cross(n1, n3), ab) > 0;
    const int32_t slot3 = t.EdgeSlot(f3, f1);

    // The facets of the edge: a half-disk cut by the crossing facet f2.
    auto sideOfF2 = [&](auto middle) { fn.Set(facetMesh, Dot(middle(), n2) < 0); };
    const Ray rays1[3] = { EdgeRay(t, slot, a, b), CrossingRay(t, f1, f2, into1),
      EdgeRay(t, slot, b, a) };
    EmitFacetLooplets(t, f1, rays1, 3, false, fn, sideOfF2, vertexIndex, out);
    const Ray rays3[3] = { EdgeRay(t, slot3, b, a), CrossingRay(t, f3, f2, into3),
      EdgeRay(t, slot3, a, b) };
    EmitFacetLooplets(t, f3, rays3, 3, false, fn, sideOfF2, vertexIndex, out);

    // The crossing facet: a disk cut by the two half-planes of the edge's facets.
    auto insideEdge = [&](auto middle) {
      const Vec3 w = middle();
      const bool below1 = Dot(w, n1) < 0, below3 = Dot(w, n3) < 0;
      fn.Set(edgeMesh, convex ? (below1 && below3) : (below1 || below3));
    };
    Ray rays2[2] = { CrossingRay(t, f2, f1, into1), CrossingRay(t, f2, f3, into3) };
    SortCounterClockwise(n2, rays2, 2);
    EmitFacetLooplets(t, f2, rays2, 2, true, fn, insideEdge, vertexIndex, out);
    return;
  }

  // Order 3: in each facet two crossing lines make four sectors.
  const int32_t facets[3] = { v.A, v.B, v.C };
  for (int i = 0; i < 3; ++i)
  {
    const int32_t f = facets[i], g = facets[(i + 1) % 3], h = facets[(i + 2) % 3];
    const Vec3 cg = Cross(t.Planes[f].n, t.Planes[g].n), ch = Cross(t.Planes[f].n, t.Planes[h].n);
    Ray rays[4] = { { cg, g, 1 }, { -cg, g, -1 }, { ch, h, 1 }, { -ch, h, -1 } };
    SortCounterClockwise(t.Planes[f].n, rays, 4);
    const int meshG = t.FacetMesh[g], meshH = t.FacetMesh[h];
    auto sides = [&](auto middle) {
      const Vec3 w = middle();
      fn.Set(meshG, Dot(w, t.Planes[g].n) < 0);
      fn.Set(meshH, Dot(w, t.Planes[h].n) < 0);
    };
    EmitFacetLooplets(t, f, rays, 4, true, fn, sides, vertexIndex, out);
  }
}
}
