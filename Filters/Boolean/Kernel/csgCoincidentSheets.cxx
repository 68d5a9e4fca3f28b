// SPDX-License-Identifier: BSD-3-Clause
#include "csgCoincidentSheets.h"

#include "csgExactTriangulation.h"
#include "csgSheetCrossings.h"
#include "csgTessellation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <tbb/parallel_sort.h>

namespace csg
{
namespace
{
struct PlaneKey
{
  Plane Canonical; // normal with its largest component positive
  int8_t Sign;     // the facet's orientation relative to it
  int32_t Facet;
  std::array<int64_t, 4> Cell; // of the sorting grid
  uint64_t Hash;               // of Cell, compared first
  std::array<Int128, 4>
    Exact; // exact mode: the plane's coefficients over their gcd, same sign rule
};

/** Exact mode: the plane's coefficients divided by their greatest common divisor and signed so
 * that the normal's largest component is positive: equal exactly for one plane. */
std::array<Int128, 4> CanonicalPlane(const IntPlane& plane, int8_t& sign)
{
  using Unsigned = unsigned __int128;
  auto magnitude = [](Int128 v) {
    return v < 0 ? -static_cast<Unsigned>(v) : static_cast<Unsigned>(v);
  };
  Unsigned divisor = 0;
  for (Int128 c : { plane.n[0], plane.n[1], plane.n[2], plane.d })
  {
    for (Unsigned a = magnitude(c); a != 0;)
    {
      const Unsigned r = divisor % a;
      divisor = a;
      a = r;
    }
  }
  sign = plane.n[DominantAxis(plane)] > 0 ? 1 : -1;
  std::array<Int128, 4> key;
  for (int i = 0; i < 4; ++i)
  {
    key[i] = sign * ((i < 3 ? plane.n[i] : plane.d) / static_cast<Int128>(divisor));
  }
  return key;
}

Vec3 Point(const OutputPolygons& p, int64_t id)
{
  return Vec3(&p.Points[3 * id]);
}

double Area(const OutputPolygons& p, int64_t k)
{
  Vec3 n;
  const Vec3 o = Point(p, p.Ids[p.Offsets[k]]);
  for (int64_t c = p.Offsets[k] + 1; c + 1 < p.Offsets[k + 1]; ++c)
  {
    n = n + Cross(Point(p, p.Ids[c]) - o, Point(p, p.Ids[c + 1]) - o);
  }
  return 0.5 * Norm(n);
}

/** Is x (on the plane) inside polygon `k`, by the winding around `normal`? */
bool Covers(const OutputPolygons& p, int64_t k, const Vec3& normal, const Vec3& x)
{
  for (int64_t c = p.Offsets[k]; c < p.Offsets[k + 1]; ++c)
  {
    const int64_t next = c + 1 < p.Offsets[k + 1] ? c + 1 : p.Offsets[k];
    const Vec3 a = Point(p, p.Ids[c]), b = Point(p, p.Ids[next]);
    if (Dot(Cross(b - a, x - a), normal) < 0)
    {
      return false;
    }
  }
  return true;
}

/** The polygons not `removed`, in order. */
void DropPolygons(OutputPolygons& p, const std::vector<uint8_t>& removed)
{
  OutputPolygons kept;
  kept.Points = std::move(p.Points);
  for (size_t k = 0; k < removed.size(); ++k)
  {
    if (!removed[k])
    {
      kept.AddFrom(p, k);
    }
  }
  p = std::move(kept);
}

/** A polygon edge as walked: from, to, and the corner that starts it. */
struct Walk
{
  int64_t From, To, Corner;
  bool operator<(const Walk& o) const
  {
    return From != o.From ? From < o.From : (To != o.To ? To < o.To : Corner < o.Corner);
  }
};

/**
 * The walks in excess of their reverse, sorted: once where the surface is open along a
 * manifold edge; none where an edge (even a non-manifold one, where sheets meet) is walked as
 * often each way.
 */
std::vector<Walk> ExcessWalks(const OutputPolygons& p)
{
  std::vector<Walk> walks;
  for (size_t k = 0; k + 1 < p.Offsets.size(); ++k)
  {
    for (int64_t c = p.Offsets[k]; c < p.Offsets[k + 1]; ++c)
    {
      walks.push_back({ p.Ids[c], p.Ids[c + 1 < p.Offsets[k + 1] ? c + 1 : p.Offsets[k]], c });
    }
  }
  tbb::parallel_sort(walks.begin(), walks.end());
  auto same = [](const Walk& x, int64_t from, int64_t to) { return x.From == from && x.To == to; };
  std::vector<Walk> excess;
  for (size_t i = 0, j = 0; i < walks.size(); i = j)
  {
    while (j < walks.size() && same(walks[j], walks[i].From, walks[i].To))
    {
      ++j;
    }
    size_t reverse = 0;
    for (auto it =
           std::lower_bound(walks.begin(), walks.end(), Walk{ walks[i].To, walks[i].From, 0 });
         it != walks.end() && same(*it, walks[i].To, walks[i].From); ++it)
    {
      ++reverse;
    }
    for (size_t k = i + std::min(j - i, reverse); k < j; ++k)
    {
      excess.push_back(walks[k]);
    }
  }
  return excess;
}
}

bool CancelCoincidentSheets(
  const Topology& t, OutputPolygons& polygons, const OutputVertexOf& vertexOf)
{
  // Planes of the input facets the output keeps, in canonical form, sorted to find equal ones.
  std::vector<PlaneKey> keys;
  {
    std::vector<uint8_t> used(t.GetNumberOfFacets(), 0);
    size_t count = 0;
    for (int32_t f : polygons.Facet)
    {
      count += !used[f];
      used[f] = 1;
    }
    keys.reserve(count);
    for (int32_t f = 0; f < t.GetNumberOfFacets(); ++f)
    {
      if (!used[f])
      {
        continue;
      }
      Plane p = t.OriginalPlanes[f];
      const Vec3& n = p.n;
      const double largest = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z)
        ? n.x
        : (std::fabs(n.y) >= std::fabs(n.z) ? n.y : n.z);
      const int8_t sign = largest >= 0 ? 1 : -1;
      if (sign < 0)
      {
        p.n = -p.n;
        p.d = -p.d;
      }
      keys.push_back({ p, sign, f, {}, 0, {} });
      if (t.Exact)
      {
        keys.back().Exact = CanonicalPlane(t.IntPlanes[f], keys.back().Sign);
        if (keys.back().Sign != sign)
        {
          keys.back().Canonical.n = -keys.back().Canonical.n;
          keys.back().Canonical.d = -keys.back().Canonical.d;
        }
      }
    }
  }
  // Offsets carry the rounding of coordinates far from the origin, not of the model's size.
  double magnitude = t.WorldDiagonal();
  for (const Vec3& q : t.OriginalPoints)
  {
    magnitude = std::max({ magnitude, std::fabs(q.x), std::fabs(q.y), std::fabs(q.z) });
  }
  const double distance = 1e-10 * magnitude;
  // Sorted by their cell on a grid ten times coarser than the tolerance, so that planes equal
  // up to rounding sit next to each other: an exact order could put the opposite face of a
  // prism (the same normal up to an ulp, another offset) between them. Cells are compared by
  // a hash first, which settles almost every comparison in one step.
  for (PlaneKey& key : keys)
  {
    const Plane& p = key.Canonical;
    key.Cell = { std::llround(p.n.x * 1e9), std::llround(p.n.y * 1e9), std::llround(p.n.z * 1e9),
      std::llround(p.d / (10 * distance)) };
    key.Hash = 0;
    for (int64_t c : key.Cell)
    {
      key.Hash =
        (key.Hash ^
          (static_cast<uint64_t>(c) + 0x9e3779b97f4a7c15ull + (key.Hash << 6) + (key.Hash >> 2))) *
        0xbf58476d1ce4e5b9ull;
    }
  }
  // Exact mode: sorted by the exact plane instead, and only one plane is grouped.
  tbb::parallel_sort(keys.begin(), keys.end(), [&](const PlaneKey& a, const PlaneKey& b) {
    if (t.Exact)
    {
      return a.Exact != b.Exact ? a.Exact < b.Exact : a.Facet < b.Facet;
    }
    return a.Hash != b.Hash ? a.Hash < b.Hash
                            : (a.Cell != b.Cell ? a.Cell < b.Cell : a.Facet < b.Facet);
  });
  auto samePlane = [&](const PlaneKey& a, const PlaneKey& b) {
    return t.Exact ? a.Exact == b.Exact
                   : Norm(a.Canonical.n - b.Canonical.n) <= 1e-10 &&
        std::fabs(a.Canonical.d - b.Canonical.d) <= distance;
  };
  std::vector<int32_t> facetGroup(t.GetNumberOfFacets(), -1);
  std::vector<int8_t> facetSign(t.GetNumberOfFacets(), 0);
  std::vector<Vec3> groupNormal;
  for (size_t g = 0; g < keys.size();)
  {
    size_t end = g + 1;
    bool severalInputs = false;
    while (end < keys.size() && samePlane(keys[end], keys[g]))
    {
      severalInputs |= t.FacetMesh[keys[end].Facet] != t.FacetMesh[keys[g].Facet];
      ++end;
    }
    if (severalInputs)
    {
      for (size_t k = g; k < end; ++k)
      {
        facetGroup[keys[k].Facet] = static_cast<int32_t>(groupNormal.size());
        facetSign[keys[k].Facet] = keys[k].Sign;
      }
      groupNormal.push_back(keys[g].Canonical.n);
    }
    g = end;
  }
  if (groupNormal.empty())
  {
    return false;
  }

  // Polygons of each shared plane, with their orientation along its normal.
  const int64_t count = static_cast<int64_t>(polygons.Facet.size());
  // Slivers the weld flattened have no area to cancel: they are dropped, not overlaid.
  std::vector<std::vector<int64_t>> members(groupNormal.size()), flat(groupNormal.size());
  std::vector<uint8_t> positive(groupNormal.size(), 0), negative(groupNormal.size(), 0);
  const double tinyArea = 1e-12 * t.WorldDiagonal() * t.WorldDiagonal();
  for (int64_t k = 0; k < count; ++k)
  {
    const int32_t group = facetGroup[polygons.Facet[k]];
    if (group < 0)
    {
      continue;
    }
    if (!vertexOf && Area(polygons, k) <= tinyArea)
    {
      flat[group].push_back(k);
      continue;
    }
    members[group].push_back(k);
    const bool alongNormal = (facetSign[polygons.Facet[k]] > 0) != (polygons.Flipped[k] != 0);
    (alongNormal ? positive : negative)[group] = 1;
  }

  Tessellator tessellator;
  std::vector<uint8_t> removed(count, 0), repeated(count, 0);
  OutputPolygons added;
  bool changed = false;
  // Exact mode: the positions in grid steps of the points the splitting adds.
  const int64_t originalPoints = static_cast<int64_t>(polygons.Points.size() / 3);
  std::vector<Vec3> newSteps;
  if (vertexOf)
  {
    std::vector<std::vector<int64_t>> overlaid(groupNormal.size());
    for (size_t g = 0; g < groupNormal.size(); ++g)
    {
      if (positive[g] && negative[g])
      {
        overlaid[g] = members[g];
      }
    }
    repeated = SplitSheetCrossings(t, overlaid, vertexOf, polygons, newSteps);
    changed = std::find(repeated.begin(), repeated.end(), 1) != repeated.end();
  }
  for (size_t g = 0; g < groupNormal.size(); ++g)
  {
    if (!positive[g] || !negative[g])
    {
      continue; // one orientation only: nothing can cancel
    }
    // Loops over local point ids, each winding +1 or -1 around the plane's normal: the
    // polygons, or in exact mode the walks of their edges that do not cancel.
    std::vector<std::vector<int64_t>> sheets;
    if (vertexOf)
    {
      sheets = SheetBoundary(polygons, members[g]);
    }
    for (int64_t k : vertexOf ? std::vector<int64_t>() : members[g])
    {
      sheets.emplace_back(
        polygons.Ids.begin() + polygons.Offsets[k], polygons.Ids.begin() + polygons.Offsets[k + 1]);
    }
    std::vector<Vec3> local;
    std::vector<int64_t> global;
    std::unordered_map<int64_t, int32_t> localId;
    std::vector<int32_t> loopOffsets{ 0 }, loopPoints;
    for (const std::vector<int64_t>& sheet : sheets)
    {
      for (int64_t id : sheet)
      {
        const auto found = localId.emplace(id, static_cast<int32_t>(global.size()));
        if (found.second)
        {
          global.push_back(id);
          local.push_back(Point(polygons, id));
        }
        loopPoints.push_back(found.first->second);
      }
      loopOffsets.push_back(static_cast<int32_t>(loopPoints.size()));
    }
    const Vec3& normal = groupNormal[g];
    std::vector<Vec3> all(local);
    std::vector<int32_t> triangles[2];
    bool failed = false;
    if (vertexOf)
    {
      // Exact mode: the loops meet at common points only (SplitSheetCrossings), so the regions
      // where they wind +1 and -1 are triangulated on their lattice positions as they are.
      std::vector<Vec3> steps;
      steps.reserve(global.size());
      for (int64_t id : global)
      {
        steps.push_back(
          id < originalPoints ? vertexOf(id).Position : newSteps[id - originalPoints]);
      }
      for (int side = 0; side < 2 && !failed; ++side)
      {
        failed = !TriangulateWinding(
          loopOffsets, loopPoints, steps.data(), normal, true, side == 1, triangles[side]);
      }
    }
    for (int side = 0; side < 2 && !failed && !vertexOf; ++side)
    {
      std::vector<Vec3> created;
      std::vector<int32_t> boundaryOffsets, boundaryPoints;
      const int32_t firstCreated = static_cast<int32_t>(all.size());
      failed = !tessellator.Overlay(loopOffsets, loopPoints, local.data(), normal, side == 1,
        firstCreated, created, boundaryOffsets, boundaryPoints);
      all.insert(all.end(), created.begin(), created.end());
      // A crossing of two triangulations' diagonals is no corner of the region: drop it, or it
      // would split an edge that the neighbouring facets do not split. GLU places some such
      // crossings by single-precision weights, so "straight" allows turns of ~1e-6.
      std::vector<int32_t> offsets{ 0 }, loops;
      for (size_t l = 0; l + 1 < boundaryOffsets.size(); ++l)
      {
        const int32_t begin = boundaryOffsets[l], end = boundaryOffsets[l + 1];
        for (int32_t k = begin; k < end; ++k)
        {
          const int32_t id = boundaryPoints[k];
          const Vec3& prev = all[boundaryPoints[k > begin ? k - 1 : end - 1]];
          const Vec3& next = all[boundaryPoints[k + 1 < end ? k + 1 : begin]];
          const Vec3 turn = Cross(all[id] - prev, next - all[id]);
          if (id < firstCreated || Norm(turn) > 1e-6 * Norm(next - prev) * Norm(next - prev))
          {
            loops.push_back(id);
          }
        }
        offsets.push_back(static_cast<int32_t>(loops.size()));
      }
      failed =
        failed || !tessellator.Tessellate(offsets, loops, all.data(), normal, triangles[side]);
    }
    if (failed)
    {
      continue;
    }
    const int32_t firstCreated = static_cast<int32_t>(local.size());

    // New points join the output; each triangle keeps the facet of a polygon that covers it.
    const int64_t base = static_cast<int64_t>(polygons.Points.size() / 3);
    for (size_t p = local.size(); p < all.size(); ++p)
    {
      added.Points.insert(added.Points.end(), { all[p].x, all[p].y, all[p].z });
    }
    auto id = [&](int32_t i) {
      return i < firstCreated ? global[i]
                              : base + static_cast<int64_t>(added.Points.size() / 3) -
          static_cast<int64_t>(all.size() - local.size()) + (i - firstCreated);
    };
    for (int side = 0; side < 2; ++side)
    {
      for (size_t k = 0; k < triangles[side].size(); k += 3)
      {
        int32_t corner[3] = { triangles[side][k], triangles[side][k + 1], triangles[side][k + 2] };
        if (side == 1)
        {
          std::swap(corner[1], corner[2]); // the negative region faces -normal
        }
        const Vec3 centroid = (1.0 / 3.0) * (all[corner[0]] + all[corner[1]] + all[corner[2]]);
        int64_t source = -1;
        for (int64_t m : members[g])
        {
          const bool alongNormal = (facetSign[polygons.Facet[m]] > 0) != (polygons.Flipped[m] != 0);
          if (alongNormal == (side == 0) &&
            Covers(polygons, m, side == 0 ? normal : -normal, centroid))
          {
            source = m;
            break;
          }
        }
        if (source < 0)
        {
          source = members[g].front();
        }
        const int64_t ids[3] = { id(corner[0]), id(corner[1]), id(corner[2]) };
        added.Add(ids, 3, polygons.Facet[source], polygons.Flipped[source]);
      }
    }
    for (const auto* list : { &members[g], &flat[g] })
    {
      for (int64_t k : *list)
      {
        removed[k] = 1;
      }
    }
    changed = true;
  }
  if (!changed)
  {
    return false;
  }

  OutputPolygons kept;
  kept.Points = std::move(polygons.Points);
  kept.Points.insert(kept.Points.end(), added.Points.begin(), added.Points.end());
  for (int64_t k = 0; k < count; ++k)
  {
    if (!removed[k] && repeated[k])
    {
      for (const std::vector<int64_t>& part : SimpleParts(polygons, k))
      {
        kept.Add(part.data(), part.size(), polygons.Facet[k], polygons.Flipped[k]);
      }
    }
    else if (!removed[k])
    {
      kept.AddFrom(polygons, static_cast<size_t>(k));
    }
  }
  for (size_t k = 0; k + 1 < added.Offsets.size(); ++k)
  {
    kept.AddFrom(added, k);
  }
  polygons = std::move(kept);
  return true;
}

void DropFlatPolygons(OutputPolygons& p, double tinyArea)
{
  std::vector<uint8_t> removed(p.Facet.size());
  for (size_t k = 0; k < removed.size(); ++k)
  {
    removed[k] = Area(p, static_cast<int64_t>(k)) <= tinyArea;
  }
  DropPolygons(p, removed);
}

std::vector<uint8_t> FlatPolygonPoints(const OutputPolygons& p, double tinyArea)
{
  std::vector<uint8_t> points;
  for (size_t k = 0; k + 1 < p.Offsets.size(); ++k)
  {
    if (Area(p, static_cast<int64_t>(k)) <= tinyArea)
    {
      points.resize(p.Points.size() / 3, 0);
      for (int64_t c = p.Offsets[k]; c < p.Offsets[k + 1]; ++c)
      {
        points[p.Ids[c]] = 1;
      }
    }
  }
  return points;
}

int64_t CountUnmatchedEdges(const OutputPolygons& p)
{
  const std::vector<Walk> excess = ExcessWalks(p);
  int64_t unmatched = 0;
  for (size_t k = 0; k < excess.size(); ++k)
  {
    unmatched += k == 0 || excess[k].From != excess[k - 1].From || excess[k].To != excess[k - 1].To;
  }
  return unmatched;
}

void DropDanglingSlivers(OutputPolygons& p, double tinyArea)
{
  const int64_t count = static_cast<int64_t>(p.Facet.size());
  std::vector<uint8_t> flat(count), removed(count, 0);
  std::vector<int64_t> solidUses(p.Points.size() / 3, 0);
  bool any = false;
  for (int64_t k = 0; k < count; ++k)
  {
    flat[k] = Area(p, k) <= tinyArea;
    any |= flat[k] != 0;
    for (int64_t c = p.Offsets[k]; c < p.Offsets[k + 1] && !flat[k]; ++c)
    {
      ++solidUses[p.Ids[c]];
    }
  }
  if (!any)
  {
    return;
  }
  for (int64_t k = 0; k < count; ++k)
  {
    for (int64_t c = p.Offsets[k]; c < p.Offsets[k + 1] && flat[k] && !removed[k]; ++c)
    {
      removed[k] = solidUses[p.Ids[c]] == 0;
    }
  }
  DropPolygons(p, removed);
}

void DropExcessSlivers(OutputPolygons& p, double tinyArea)
{
  const int64_t count = static_cast<int64_t>(p.Facet.size());
  std::vector<int64_t> flat;
  for (int64_t k = 0; k < count; ++k)
  {
    if (Area(p, k) <= tinyArea)
    {
      flat.push_back(k);
    }
  }
  if (flat.empty())
  {
    return;
  }
  auto forEachEdge = [&](int64_t k, auto&& visit) {
    for (int64_t c = p.Offsets[k]; c < p.Offsets[k + 1]; ++c)
    {
      visit(p.Ids[c], p.Ids[c + 1 < p.Offsets[k + 1] ? c + 1 : p.Offsets[k]]);
    }
  };
  // Walks counted only on the flat polygons' edges, both ways: one pass over the rest.
  std::vector<std::pair<int64_t, int64_t>> edges;
  for (int64_t k : flat)
  {
    forEachEdge(k, [&](int64_t a, int64_t b) {
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
    });
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<int64_t> walked(edges.size(), 0);
  auto slot = [&](int64_t a, int64_t b) {
    const auto it = std::lower_bound(edges.begin(), edges.end(), std::make_pair(a, b));
    return it != edges.end() && *it == std::make_pair(a, b) ? it - edges.begin() : -1;
  };
  for (int64_t k = 0; k < count; ++k)
  {
    forEachEdge(k, [&](int64_t a, int64_t b) {
      const auto i = slot(a, b);
      if (i >= 0)
      {
        ++walked[i];
      }
    });
  }
  std::vector<uint8_t> removed(count, 0);
  for (int64_t k : flat)
  {
    bool excess = true;
    forEachEdge(
      k, [&](int64_t a, int64_t b) { excess = excess && walked[slot(a, b)] > walked[slot(b, a)]; });
    if (excess)
    {
      removed[k] = 1;
      forEachEdge(k, [&](int64_t a, int64_t b) { --walked[slot(a, b)]; });
    }
  }
  DropPolygons(p, removed);
}

int64_t CloseTJunctions(OutputPolygons& p, double tolerance, double onEdge)
{
  const int64_t count = static_cast<int64_t>(p.Facet.size());
  const std::vector<Walk> open = ExcessWalks(p);
  if (open.empty())
  {
    return 0;
  }
  std::vector<uint8_t> used(open.size(), 0);
  std::vector<std::pair<int64_t, int64_t>> inserted; // (corner, point after it), in order
  int64_t split = 0;
  std::vector<size_t> chain;
  for (size_t e = 0; e < open.size(); ++e)
  {
    if (used[e])
    {
      continue;
    }
    // Back from To to From along open edges, each step nearer From, close to the segment.
    const Vec3 a = Point(p, open[e].From), b = Point(p, open[e].To);
    const Vec3 ab = b - a;
    const double length2 = Dot(ab, ab);
    chain.clear();
    int64_t at = open[e].To;
    double along = 1;
    while (at != open[e].From && chain.size() < 16)
    {
      size_t step = open.size();
      auto it = std::lower_bound(open.begin(), open.end(), Walk{ at, INT64_MIN, 0 });
      for (; it != open.end() && it->From == at; ++it)
      {
        const size_t i = static_cast<size_t>(it - open.begin());
        if (used[i] || i == e)
        {
          continue;
        }
        if (it->To == open[e].From)
        {
          step = i;
          break;
        }
        const Vec3 x = Point(p, it->To) - a;
        const double u = Dot(x, ab) / length2;
        if (u > 0 && u < along && Norm(x - u * ab) <= tolerance)
        {
          step = i;
          along = u;
          break;
        }
      }
      if (step == open.size())
      {
        break;
      }
      chain.push_back(step);
      at = open[step].To;
    }
    if (at != open[e].From || chain.size() < 2)
    {
      continue;
    }
    used[e] = 1;
    for (size_t k = chain.size() - 1; k > 0; --k)
    {
      used[chain[k]] = 1;
      inserted.emplace_back(open[e].Corner, open[chain[k]].From);
    }
    used[chain[0]] = 1;
    ++split;
  }
  std::vector<int64_t> ends;
  for (size_t e = 0; e < open.size(); ++e)
  {
    if (!used[e])
    {
      ends.push_back(open[e].From);
      ends.push_back(open[e].To);
    }
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  std::vector<std::pair<double, int64_t>> along;
  for (size_t e = 0; e < open.size(); ++e)
  {
    if (used[e])
    {
      continue;
    }
    const Vec3 a = Point(p, open[e].From), ab = Point(p, open[e].To) - a;
    const double length2 = Dot(ab, ab);
    along.clear();
    for (int64_t id : ends)
    {
      const Vec3 x = Point(p, id) - a;
      const double u = Dot(x, ab) / length2;
      if (id != open[e].From && id != open[e].To && u > 0 && u < 1 && Norm(x - u * ab) <= onEdge)
      {
        along.emplace_back(u, id);
      }
    }
    if (!along.empty())
    {
      std::sort(along.begin(), along.end());
      for (const auto& [u, id] : along)
      {
        inserted.emplace_back(open[e].Corner, id);
      }
      ++split;
    }
  }
  if (split == 0)
  {
    return 0;
  }

  std::stable_sort(inserted.begin(), inserted.end(),
    [](const auto& x, const auto& y) { return x.first < y.first; });
  OutputPolygons out;
  out.Points = std::move(p.Points);
  Tessellator tessellator;
  std::vector<int32_t> loopOffsets, loop, triangles;
  std::vector<Vec3> corners;
  std::vector<int64_t> ids;
  auto next = inserted.begin();
  for (int64_t k = 0; k < count; ++k)
  {
    ids.clear();
    for (int64_t c = p.Offsets[k]; c < p.Offsets[k + 1]; ++c)
    {
      ids.push_back(p.Ids[c]);
      for (; next != inserted.end() && next->first == c; ++next)
      {
        ids.push_back(next->second);
      }
    }
    auto add = [&](const int64_t* first, size_t n) { out.Add(first, n, p.Facet[k], p.Flipped[k]); };
    const int64_t size = p.Offsets[k + 1] - p.Offsets[k];
    if (size != 3 || ids.size() == 3)
    {
      add(ids.data(), ids.size());
      continue;
    }
    // A split triangle stays triangles (its corners keep their plane's orientation).
    corners.clear();
    loop.clear();
    for (int64_t id : ids)
    {
      loop.push_back(static_cast<int32_t>(corners.size()));
      corners.push_back(Vec3(&out.Points[3 * id]));
    }
    const int64_t* corner = &p.Ids[p.Offsets[k]];
    const Vec3 first(&out.Points[3 * corner[0]]);
    const Vec3 normal = Normalized(
      Cross(Vec3(&out.Points[3 * corner[1]]) - first, Vec3(&out.Points[3 * corner[2]]) - first));
    loopOffsets = { 0, static_cast<int32_t>(loop.size()) };
    triangles.clear();
    if (!tessellator.Tessellate(loopOffsets, loop, corners.data(), normal, triangles))
    {
      // A sliver without area has no ears: a fan keeps it closed, its triangles as flat as it
      // was (the topology pass absorbs flat triangles).
      for (int32_t fan = 1; fan + 1 < static_cast<int32_t>(loop.size()); ++fan)
      {
        triangles.insert(triangles.end(), { 0, fan, fan + 1 });
      }
    }
    for (size_t t = 0; t < triangles.size(); t += 3)
    {
      const int64_t triangle[3] = { ids[triangles[t]], ids[triangles[t + 1]],
        ids[triangles[t + 2]] };
      add(triangle, 3);
    }
  }
  p = std::move(out);
  return split;
}
}
