// SPDX-License-Identifier: BSD-3-Clause
#include "csgLooplets.h"

#include "csgExactPredicates.h"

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
  return { t.Points[toward] - t.Points[from], t.FacetNeighbors[slot],
    int8_t(toward > from ? 1 : -1) };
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
 * run from rays[0] to rays.back() and the rest is outside the facet. `classify(s, middle)` sets
 * the bits of the vertex's other inputs for sector s, in direction middle(): a sector's middle
 * that is only computed where some input's side depends on it (exact mode decides by s).
 */
template <class Classify>
void EmitFacetLooplets(const Topology& t, int32_t f, const Ray* rays, int count, bool cyclic,
  LocalFunction& fn, Classify&& classify, int32_t vertexIndex, LoopletList& out)
{
  const int mesh = t.FacetMesh[f];
  const int sectors = cyclic ? count : count - 1;
  int8_t state[4]; // +1 kept as F^+, -1 kept as F^-, 0 not on the output surface
  for (int s = 0; s < sectors; ++s)
  {
    classify(s, [&] {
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
      EmitFacetLooplets(
        t, f, rays, 2, false, fn, [](int, auto) {}, vertexIndex, out);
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
    // Exact mode: every decision here follows from which side of f2 the edge goes to,
    // sigma = sign(n2 . (b - a)): the crossing rays' senses (the identity (a x b).(c x d) =
    // (a.c)(b.d) - (a.d)(b.c) with n1 . (b - a) = 0), and the sectors' sides, since each
    // sector's side of the planes that bound it is its bounding rays'.
    int sigma = 0;
    if (t.Exact)
    {
      const GridPoint &pa = t.GridPoints[a], &pb = t.GridPoints[b];
      Int128 along = 0;
      for (int i = 0; i < 3; ++i)
      {
        along += t.IntPlanes[f2].n[i] * (static_cast<Int128>(pb.x[i]) - pa.x[i]);
      }
      sigma = Sign(along);
    }
    auto crossing = [&](int32_t f, int32_t g, const Vec3& side, int sense) {
      return t.Exact
        ? CrossingRay(t, f, g, static_cast<double>(sense) * Cross(t.Planes[f].n, t.Planes[g].n))
        : CrossingRay(t, f, g, side);
    };

    // The facets of the edge: a half-disk cut by the crossing facet f2 (its sector 0 lies
    // toward b in f1, toward a in f3).
    auto sideOfF2 = [&](int towardB) {
      return [&, towardB](int sector, auto middle) {
        fn.Set(facetMesh,
          t.Exact ? (sector == 0) == towardB ? sigma < 0 : sigma > 0 : Dot(middle(), n2) < 0);
      };
    };
    const Ray rays1[3] = { EdgeRay(t, slot, a, b), crossing(f1, f2, into1, sigma),
      EdgeRay(t, slot, b, a) };
    EmitFacetLooplets(t, f1, rays1, 3, false, fn, sideOfF2(1), vertexIndex, out);
    const Ray rays3[3] = { EdgeRay(t, slot3, b, a), crossing(f3, f2, into3, -sigma),
      EdgeRay(t, slot3, a, b) };
    EmitFacetLooplets(t, f3, rays3, 3, false, fn, sideOfF2(0), vertexIndex, out);

    // The crossing facet: a disk cut by the two half-planes of the edge's facets (exact mode:
    // inside the edge's input on the sector from f1's ray to f3's when sigma < 0).
    auto insideEdge = [&](int sector, auto middle) {
      if (t.Exact)
      {
        fn.Set(edgeMesh, sector == 0 ? sigma < 0 : sigma > 0);
        return;
      }
      const Vec3 w = middle();
      const bool below1 = Dot(w, n1) < 0, below3 = Dot(w, n3) < 0;
      fn.Set(edgeMesh, convex ? (below1 && below3) : (below1 || below3));
    };
    Ray rays2[2] = { crossing(f2, f1, into1, -sigma), crossing(f2, f3, into3, sigma) };
    if (!t.Exact)
    {
      SortCounterClockwise(n2, rays2, 2);
    }
    EmitFacetLooplets(t, f2, rays2, 2, true, fn, insideEdge, vertexIndex, out);
    return;
  }

  // Order 3: in each facet two crossing lines make four sectors. Exact mode: with
  // T = sign det(n_f, n_g, n_h), cg = n_f x n_g and ch = n_f x n_h, ch is T quarter turns from
  // cg around n_f ((cg x ch) . n_f = det |n_f|^2), ch . n_g = -T det and cg . n_h = T det:
  // the order of the rays and each sector's sides (those of its bounding rays) follow.
  const int32_t facets[3] = { v.A, v.B, v.C };
  for (int i = 0; i < 3; ++i)
  {
    const int32_t f = facets[i], g = facets[(i + 1) % 3], h = facets[(i + 2) % 3];
    const Vec3 cg = Cross(t.Planes[f].n, t.Planes[g].n), ch = Cross(t.Planes[f].n, t.Planes[h].n);
    const int meshG = t.FacetMesh[g], meshH = t.FacetMesh[h];
    if (t.Exact)
    {
      const int turn = TripleSign(t.IntPlanes[f], t.IntPlanes[g], t.IntPlanes[h]);
      // Counter-clockwise from cg; the h-ray between cg and -cg is ch when T > 0.
      const Ray rays[4] = { { cg, g, 1 }, turn > 0 ? Ray{ ch, h, 1 } : Ray{ -ch, h, -1 },
        { -cg, g, -1 }, turn > 0 ? Ray{ -ch, h, -1 } : Ray{ ch, h, 1 } };
      auto sides = [&](int sector, auto) {
        // Sector s runs from rays[s] to rays[s + 1]: one g-ray and one h-ray.
        const Ray& first = rays[sector];
        const Ray& second = rays[(sector + 1) % 4];
        const Ray& gRay = first.Line == g ? first : second;
        const Ray& hRay = first.Line == g ? second : first;
        fn.Set(meshG, hRay.Sign * -turn < 0); // sign(h-ray . n_g)
        fn.Set(meshH, gRay.Sign * turn < 0);  // sign(g-ray . n_h)
      };
      EmitFacetLooplets(t, f, rays, 4, true, fn, sides, vertexIndex, out);
      continue;
    }
    Ray rays[4] = { { cg, g, 1 }, { -cg, g, -1 }, { ch, h, 1 }, { -ch, h, -1 } };
    SortCounterClockwise(t.Planes[f].n, rays, 4);
    auto sides = [&](int, auto middle) {
      const Vec3 w = middle();
      fn.Set(meshG, Dot(w, t.Planes[g].n) < 0);
      fn.Set(meshH, Dot(w, t.Planes[h].n) < 0);
    };
    EmitFacetLooplets(t, f, rays, 4, true, fn, sides, vertexIndex, out);
  }
}
}
