// SPDX-License-Identifier: BSD-3-Clause
#include "csgCoincidentSheets.h"

#include "csgExactTriangulation.h"
#include "csgSheetCrossings.h"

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
  std::array<Int128, 4> Exact; // the plane's coefficients over their gcd, canonical sign
  int8_t Sign;                 // the facet's orientation relative to it
  int32_t Facet;
};

/** The plane's coefficients divided by their greatest common divisor and signed so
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

}

bool CancelCoincidentSheets(const Topology& t, OutputPolygons& polygons,
  const OutputVertexOf& vertexOf, bool outputTriangles, FacetCounts& counts)
{
  // The exact planes of the input facets the output keeps, canonical, sorted to find equal
  // ones.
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
      if (used[f])
      {
        PlaneKey key;
        key.Facet = f;
        key.Exact = CanonicalPlane(t.IntPlanes[f], key.Sign);
        keys.push_back(key);
      }
    }
  }
  tbb::parallel_sort(keys.begin(), keys.end(), [](const PlaneKey& a, const PlaneKey& b) {
    return a.Exact != b.Exact ? a.Exact < b.Exact : a.Facet < b.Facet;
  });
  std::vector<int32_t> facetGroup(t.GetNumberOfFacets(), -1);
  std::vector<int8_t> facetSign(t.GetNumberOfFacets(), 0);
  std::vector<Vec3> groupNormal;
  for (size_t g = 0; g < keys.size();)
  {
    size_t end = g + 1;
    bool severalInputs = false;
    while (end < keys.size() && keys[end].Exact == keys[g].Exact)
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
      const Vec3& n = t.Planes[keys[g].Facet].n;
      groupNormal.push_back(keys[g].Sign > 0 ? n : -n);
    }
    g = end;
  }
  if (groupNormal.empty())
  {
    return false;
  }

  // Polygons of each shared plane, with their orientation along its normal.
  const int64_t count = static_cast<int64_t>(polygons.Facet.size());
  std::vector<std::vector<int64_t>> members(groupNormal.size());
  std::vector<uint8_t> positive(groupNormal.size(), 0), negative(groupNormal.size(), 0);
  for (int64_t k = 0; k < count; ++k)
  {
    const int32_t group = facetGroup[polygons.Facet[k]];
    if (group < 0)
    {
      continue;
    }
    members[group].push_back(k);
    const bool alongNormal = (facetSign[polygons.Facet[k]] > 0) != (polygons.Flipped[k] != 0);
    (alongNormal ? positive : negative)[group] = 1;
  }

  // Where sheets of both orientations share a plane, their edges are split where they meet.
  const int64_t originalPoints = static_cast<int64_t>(polygons.Points.size() / 3);
  std::vector<Vec3> newSteps; // the positions in grid steps of the points the splitting adds
  std::vector<std::vector<int64_t>> overlaid(groupNormal.size());
  for (size_t g = 0; g < groupNormal.size(); ++g)
  {
    if (positive[g] && negative[g])
    {
      overlaid[g] = members[g];
    }
  }
  const std::vector<uint8_t> repeated =
    SplitSheetCrossings(t, overlaid, vertexOf, polygons, newSteps);
  auto stepsOf = [&](int64_t id) {
    return id < originalPoints ? vertexOf(id).Position : newSteps[id - originalPoints];
  };
  bool changed = std::find(repeated.begin(), repeated.end(), 1) != repeated.end();
  std::vector<uint8_t> removed(count, 0);
  OutputPolygons added;
  for (size_t g = 0; g < groupNormal.size(); ++g)
  {
    if (overlaid[g].empty())
    {
      continue; // one orientation only: nothing can cancel
    }
    // Loops over local point ids, each winding +1 or -1 around the plane's normal: the walks
    // of the polygons' edges that do not cancel.
    const std::vector<std::vector<int64_t>> sheets = SheetBoundary(polygons, members[g]);
    std::vector<Vec3> local, steps;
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
          steps.push_back(stepsOf(id));
        }
        loopPoints.push_back(found.first->second);
      }
      loopOffsets.push_back(static_cast<int32_t>(loopPoints.size()));
    }
    // The loops meet at common points only, so the regions where they wind +1 and -1 are
    // triangulated on their lattice positions as they are.
    const Vec3& normal = groupNormal[g];
    std::vector<int32_t> triangles[2];
    bool failed = false;
    for (int side = 0; side < 2 && !failed; ++side)
    {
      failed = !TriangulateWinding(
        loopOffsets, loopPoints, steps.data(), normal, true, side == 1, triangles[side]);
    }
    if (failed)
    {
      continue;
    }
    // Each triangle keeps the facet of a polygon that covers it.
    for (int side = 0; side < 2; ++side)
    {
      for (size_t k = 0; k < triangles[side].size(); k += 3)
      {
        int32_t corner[3] = { triangles[side][k], triangles[side][k + 1], triangles[side][k + 2] };
        if (side == 1)
        {
          std::swap(corner[1], corner[2]); // the negative region faces -normal
        }
        const Vec3 centroid =
          (1.0 / 3.0) * (local[corner[0]] + local[corner[1]] + local[corner[2]]);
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
        const int64_t ids[3] = { global[corner[0]], global[corner[1]], global[corner[2]] };
        added.Add(ids, 3, polygons.Facet[source], polygons.Flipped[source]);
      }
    }
    for (int64_t k : members[g])
    {
      removed[k] = 1;
    }
    changed = true;
  }
  if (!changed)
  {
    return false;
  }

  OutputPolygons kept;
  kept.Points = std::move(polygons.Points);
  auto keep = [&](const int64_t* ids, size_t size, int32_t facet, uint8_t flipped) {
    if (outputTriangles && size > 3)
    {
      // A triangle with the splits' points on its edges, or a fin the rounding flattened:
      // triangles on the lattice positions, else (no area) a fan, which walks the same edges.
      // Read back into another boolean, a polygon no longer flat on its grid would be refused.
      const Vec3& n = t.Planes[facet].n;
      std::vector<int32_t> offsets{ 0, static_cast<int32_t>(size) }, corners(size), tiles;
      std::vector<Vec3> at(size);
      for (size_t c = 0; c < size; ++c)
      {
        corners[c] = static_cast<int32_t>(c);
        at[c] = stepsOf(ids[c]);
      }
      const Vec3 facing = flipped ? -n : n;
      if (!TriangulateWinding(offsets, corners, at.data(), facing, false, false, tiles) ||
        tiles.size() != 3 * (size - 2))
      {
        tiles.clear();
        for (size_t c = 1; c + 1 < size; ++c)
        {
          tiles.insert(tiles.end(), { 0, static_cast<int32_t>(c), static_cast<int32_t>(c + 1) });
        }
        // The fan's triangles are counted as the tessellator counts its own: without area,
        // or turned over.
        for (size_t c = 0; c < tiles.size(); c += 3)
        {
          const Vec3 &a = at[tiles[c]], &b = at[tiles[c + 1]], &d = at[tiles[c + 2]];
          const double turn = Dot(Cross(b - a, d - b), facing);
          counts.Collapsed += turn == 0;
          counts.Inverted += turn < 0;
        }
      }
      for (size_t c = 0; c < tiles.size(); c += 3)
      {
        const int64_t tile[3] = { ids[tiles[c]], ids[tiles[c + 1]], ids[tiles[c + 2]] };
        kept.Add(tile, 3, facet, flipped);
      }
      return;
    }
    kept.Add(ids, size, facet, flipped);
  };
  for (int64_t k = 0; k < count; ++k)
  {
    if (!removed[k] && repeated[k])
    {
      for (const std::vector<int64_t>& part : SimpleParts(polygons, k))
      {
        keep(part.data(), part.size(), polygons.Facet[k], polygons.Flipped[k]);
      }
    }
    else if (!removed[k])
    {
      keep(&polygons.Ids[polygons.Offsets[k]],
        static_cast<size_t>(polygons.Offsets[k + 1] - polygons.Offsets[k]), polygons.Facet[k],
        polygons.Flipped[k]);
    }
  }
  for (size_t k = 0; k + 1 < added.Offsets.size(); ++k)
  {
    kept.AddFrom(added, k);
  }
  polygons = std::move(kept);
  return true;
}
}
