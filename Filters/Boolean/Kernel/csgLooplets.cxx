// SPDX-License-Identifier: BSD-3-Clause
#include "csgLooplets.h"

#include "csgExactPredicates.h"

#include <cmath>

namespace csg
{
namespace
{
/** A ray from the vertex in a facet: along the line the facet shares with facet `Line`. */
struct Ray
{
  int32_t Line;
  int8_t Sign; // along the line's canonical direction (Looplet)
};

/** Ray along the edge of `slot` from point `from` toward point `toward`. */
Ray EdgeRay(const Topology& t, int32_t slot, int32_t from, int32_t toward)
{
  return { t.FacetNeighbors[slot], int8_t(toward > from ? 1 : -1) };
}

/** Ray along the intersection of a facet with facet g: along n_f x n_g where `sense` > 0. */
Ray CrossingRay(int32_t g, int sense)
{
  return { g, int8_t(sense > 0 ? 1 : -1) };
}

/**
 * Emits the looplets of facet `f` at the vertex from its rays in counter-clockwise order.
 * `cyclic`: the vertex is inside the facet and the rays go all around; otherwise the sectors
 * run from rays[0] to rays.back() and the rest is outside the facet. `classify(s)` sets the
 * bits of the vertex's other inputs for sector s.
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
    classify(s);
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
        t, f, rays, 2, false, fn, [](int) {}, vertexIndex, out);
    }
    return;
  }

  if (v.Order == 2)
  {
    const int32_t f1 = v.A, slot = v.B, f2 = v.C;
    const int32_t f3 = t.FacetNeighbors[slot];
    const int32_t a = t.FacetPoints[slot], b = t.SlotEnd(f1, slot);
    const int edgeMesh = t.FacetMesh[f1], facetMesh = t.FacetMesh[f2];
    const int32_t slot3 = t.EdgeSlot(f3, f1);
    // Every decision here follows from which side of f2 the edge goes to,
    // sigma = sign(n2 . (b - a)): the crossing rays' senses (the identity (a x b).(c x d) =
    // (a.c)(b.d) - (a.d)(b.c) with n1 . (b - a) = 0), and the sectors' sides, since each
    // sector's side of the planes that bound it is its bounding rays'.
    const GridPoint &pa = t.GridPoints[a], &pb = t.GridPoints[b];
    Int128 along = 0;
    for (int i = 0; i < 3; ++i)
    {
      along += t.IntPlanes[f2].n[i] * (static_cast<Int128>(pb.x[i]) - pa.x[i]);
    }
    const int sigma = Sign(along);

    // The facets of the edge: a half-disk cut by the crossing facet f2 (its sector 0 lies
    // toward b in f1, toward a in f3).
    auto sideOfF2 = [&](int towardB) {
      return [&, towardB](
               int sector) { fn.Set(facetMesh, (sector == 0) == towardB ? sigma < 0 : sigma > 0); };
    };
    const Ray rays1[3] = { EdgeRay(t, slot, a, b), CrossingRay(f2, sigma), EdgeRay(t, slot, b, a) };
    EmitFacetLooplets(t, f1, rays1, 3, false, fn, sideOfF2(1), vertexIndex, out);
    const Ray rays3[3] = { EdgeRay(t, slot3, b, a), CrossingRay(f2, -sigma),
      EdgeRay(t, slot3, a, b) };
    EmitFacetLooplets(t, f3, rays3, 3, false, fn, sideOfF2(0), vertexIndex, out);

    // The crossing facet: a disk cut by the two half-planes of the edge's facets, inside the
    // edge's input on the sector from f1's ray to f3's when sigma < 0.
    auto insideEdge = [&](int sector) { fn.Set(edgeMesh, sector == 0 ? sigma < 0 : sigma > 0); };
    const Ray rays2[2] = { CrossingRay(f1, -sigma), CrossingRay(f3, sigma) };
    EmitFacetLooplets(t, f2, rays2, 2, true, fn, insideEdge, vertexIndex, out);
    return;
  }

  // Order 3: in each facet two crossing lines make four sectors. With
  // T = sign det(n_f, n_g, n_h), cg = n_f x n_g and ch = n_f x n_h, ch is T quarter turns from
  // cg around n_f ((cg x ch) . n_f = det |n_f|^2), ch . n_g = -T det and cg . n_h = T det:
  // the order of the rays and each sector's sides (those of its bounding rays) follow.
  const int32_t facets[3] = { v.A, v.B, v.C };
  for (int i = 0; i < 3; ++i)
  {
    const int32_t f = facets[i], g = facets[(i + 1) % 3], h = facets[(i + 2) % 3];
    const int meshG = t.FacetMesh[g], meshH = t.FacetMesh[h];
    const int turn = TripleSign(t.IntPlanes[f], t.IntPlanes[g], t.IntPlanes[h]);
    // Counter-clockwise from cg; the h-ray between cg and -cg is ch when T > 0.
    const Ray rays[4] = { { g, 1 }, { h, int8_t(turn > 0 ? 1 : -1) }, { g, -1 },
      { h, int8_t(turn > 0 ? -1 : 1) } };
    auto sides = [&](int sector) {
      // Sector s runs from rays[s] to rays[s + 1]: one g-ray and one h-ray.
      const Ray& first = rays[sector];
      const Ray& second = rays[(sector + 1) % 4];
      const Ray& gRay = first.Line == g ? first : second;
      const Ray& hRay = first.Line == g ? second : first;
      fn.Set(meshG, hRay.Sign * -turn < 0); // sign(h-ray . n_g)
      fn.Set(meshH, gRay.Sign * turn < 0);  // sign(g-ray . n_h)
    };
    EmitFacetLooplets(t, f, rays, 4, true, fn, sides, vertexIndex, out);
  }
}
}
