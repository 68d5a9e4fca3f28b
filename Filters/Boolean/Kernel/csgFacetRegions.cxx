// SPDX-License-Identifier: BSD-3-Clause
#include "csgFacetRegions.h"

#include "csgExactTriangulation.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace csg
{
namespace
{
/**
 * The boundary of facets `group` of `mesh` as loops over local point ids (`local` maps them
 * back): the directed edges whose reverse the group does not use. False when they do not
 * chain into closed loops.
 */
bool RegionLoops(const Mesh& mesh, const int64_t* group, size_t count, std::vector<int64_t>& local,
  std::vector<int32_t>& loopOffsets, std::vector<int32_t>& loopPoints)
{
  struct Edge
  {
    int64_t Lo, Hi;
    int Direction; // +1 walked Lo -> Hi, -1 Hi -> Lo
  };
  std::vector<Edge> edges;
  for (size_t g = 0; g < count; ++g)
  {
    const int64_t begin = mesh.FacetOffsets[group[g]], end = mesh.FacetOffsets[group[g] + 1];
    for (int64_t k = begin; k < end; ++k)
    {
      const int64_t a = mesh.FacetVertices[k], b = mesh.FacetVertices[k + 1 < end ? k + 1 : begin];
      edges.push_back({ std::min(a, b), std::max(a, b), a < b ? 1 : -1 });
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const Edge& x, const Edge& y) { return x.Lo != y.Lo ? x.Lo < y.Lo : x.Hi < y.Hi; });
  std::vector<std::pair<int64_t, int64_t>> boundary; // (from, to), sorted by from
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    int net = 0;
    for (; j < edges.size() && edges[j].Lo == edges[i].Lo && edges[j].Hi == edges[i].Hi; ++j)
    {
      net += edges[j].Direction;
    }
    for (; net > 0; --net)
    {
      boundary.emplace_back(edges[i].Lo, edges[i].Hi);
    }
    for (; net < 0; ++net)
    {
      boundary.emplace_back(edges[i].Hi, edges[i].Lo);
    }
    i = j;
  }
  std::sort(boundary.begin(), boundary.end());
  std::vector<uint8_t> used(boundary.size(), 0);
  local.clear();
  loopOffsets.assign(1, 0);
  loopPoints.clear();
  std::unordered_map<int64_t, int32_t> ids;
  auto localId = [&](int64_t point) {
    const auto inserted = ids.emplace(point, static_cast<int32_t>(local.size()));
    if (inserted.second)
    {
      local.push_back(point);
    }
    return inserted.first->second;
  };
  for (size_t start = 0; start < boundary.size(); ++start)
  {
    // Where loops touch at a point, any unused way out gives loops of the same region.
    for (size_t e = start; !used[e];)
    {
      used[e] = 1;
      loopPoints.push_back(localId(boundary[e].first));
      const int64_t to = boundary[e].second;
      auto next = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(to, INT64_MIN));
      while (next != boundary.end() && next->first == to && used[next - boundary.begin()])
      {
        ++next;
      }
      if (next == boundary.end() || next->first != to)
      {
        if (to != boundary[start].first)
        {
          return false;
        }
        break;
      }
      e = static_cast<size_t>(next - boundary.begin());
    }
    if (static_cast<int32_t>(loopPoints.size()) > loopOffsets.back())
    {
      loopOffsets.push_back(static_cast<int32_t>(loopPoints.size()));
    }
  }
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    if (loopOffsets[l + 1] - loopOffsets[l] < 3)
    {
      return false;
    }
  }
  return loopOffsets.size() > 1;
}
}

std::vector<int64_t> RetessellateRegions(Mesh& mesh, const std::vector<int64_t>& labels)
{
  const int64_t facets = mesh.GetNumberOfFacets();
  std::vector<int64_t> order(facets);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](int64_t a, int64_t b) { return labels[a] < labels[b]; });

  Mesh out;
  out.Points = mesh.Points;
  std::vector<int64_t> from;
  auto copyFacet = [&](int64_t f) {
    out.AddFacet(mesh.FacetVertices.begin() + mesh.FacetOffsets[f],
      mesh.FacetVertices.begin() + mesh.FacetOffsets[f + 1]);
    from.push_back(f);
  };
  std::vector<int64_t> local;
  std::vector<int32_t> loopOffsets, loopPoints, triangles;
  std::vector<Vec3> points;
  for (int64_t i = 0; i < facets;)
  {
    int64_t j = i + 1;
    while (j < facets && labels[order[j]] == labels[order[i]])
    {
      ++j;
    }
    const int64_t* group = &order[i];
    const size_t count = static_cast<size_t>(j - i);
    i = j;
    if (count == 1 || !RegionLoops(mesh, group, count, local, loopOffsets, loopPoints))
    {
      std::for_each(group, group + count, copyFacet);
      continue;
    }
    points.resize(local.size());
    for (size_t p = 0; p < local.size(); ++p)
    {
      points[p] = Vec3(&mesh.Points[3 * local[p]]);
    }
    // The region's normal from its facets (Newell): the side the triangles face.
    Vec3 normal;
    for (size_t g = 0; g < count; ++g)
    {
      const int64_t begin = mesh.FacetOffsets[group[g]], end = mesh.FacetOffsets[group[g] + 1];
      const Vec3 a(&mesh.Points[3 * mesh.FacetVertices[begin]]);
      for (int64_t k = begin + 1; k + 1 < end; ++k)
      {
        normal = normal +
          Cross(Vec3(&mesh.Points[3 * mesh.FacetVertices[k]]) - a,
            Vec3(&mesh.Points[3 * mesh.FacetVertices[k + 1]]) - a);
      }
    }
    triangles.clear();
    if (Dot(normal, normal) == 0 ||
      !TriangulateWinding(loopOffsets, loopPoints, points.data(), normal, false, false, triangles))
    {
      std::for_each(group, group + count, copyFacet);
      continue;
    }
    for (size_t t = 0; t < triangles.size(); t += 3)
    {
      out.AddFacet({ local[triangles[t]], local[triangles[t + 1]], local[triangles[t + 2]] });
      from.push_back(group[0]);
    }
  }

  // Points inside merged regions are no longer used.
  std::vector<int64_t> renumber(mesh.GetNumberOfPoints(), -1);
  mesh.Points.clear();
  for (int64_t& id : out.FacetVertices)
  {
    if (renumber[id] < 0)
    {
      renumber[id] = mesh.GetNumberOfPoints();
      mesh.Points.insert(
        mesh.Points.end(), out.Points.begin() + 3 * id, out.Points.begin() + 3 * id + 3);
    }
    id = renumber[id];
  }
  mesh.FacetOffsets = std::move(out.FacetOffsets);
  mesh.FacetVertices = std::move(out.FacetVertices);
  return from;
}
}
