// SPDX-License-Identifier: BSD-3-Clause
// Closed 2-manifold checks and volumes shared by the kernel tests: polygons as flat arrays (the
// layout of csg::Mesh and csg::NaryBooleanResult).
#ifndef csgTestTopology_h
#define csgTestTopology_h

#include "csgMesh.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace csgtest
{
struct TopologyReport
{
  int64_t Vertices = 0; // points used by a polygon
  int64_t Edges = 0;    // undirected
  int64_t Facets = 0;
  int64_t DuplicatePoints = 0; // points with the coordinates of another point
  int64_t UnusedPoints = 0;
  int64_t DegenerateFacets = 0; // fewer than 3 corners, or a point repeated in the loop
  int64_t UnmatchedEdges = 0;   // directed edge a->b with no b->a
  int64_t RepeatedEdges = 0;    // directed edge a->b used more than once (bad orientation)
  int64_t PinchedVertices = 0;  // polygons around a point do not form a single fan

  bool IsClosedManifold() const
  {
    return DuplicatePoints == 0 && UnusedPoints == 0 && DegenerateFacets == 0 &&
      UnmatchedEdges == 0 && RepeatedEdges == 0 && PinchedVertices == 0;
  }
  int64_t EulerCharacteristic() const { return Vertices - Edges + Facets; }
};

inline TopologyReport CheckTopology(const std::vector<double>& points,
  const std::vector<int64_t>& offsets, const std::vector<int64_t>& vertices)
{
  TopologyReport report;
  const int64_t numberOfPoints = static_cast<int64_t>(points.size() / 3);
  report.Facets = static_cast<int64_t>(offsets.size()) - 1;

  std::vector<std::array<double, 3>> coordinates(numberOfPoints);
  for (int64_t i = 0; i < numberOfPoints; ++i)
  {
    coordinates[i] = { points[3 * i], points[3 * i + 1], points[3 * i + 2] };
  }
  std::sort(coordinates.begin(), coordinates.end());
  report.DuplicatePoints =
    numberOfPoints - (std::unique(coordinates.begin(), coordinates.end()) - coordinates.begin());

  // Corners (point, previous, next): the directed edges are (previous, point).
  std::vector<std::array<int64_t, 3>> corners;
  corners.reserve(vertices.size());
  for (int64_t f = 0; f < report.Facets; ++f)
  {
    const int64_t begin = offsets[f], n = offsets[f + 1] - offsets[f];
    std::vector<int64_t> loop(vertices.begin() + begin, vertices.begin() + begin + n);
    std::sort(loop.begin(), loop.end());
    if (n < 3 || std::unique(loop.begin(), loop.end()) != loop.end())
    {
      ++report.DegenerateFacets;
    }
    for (int64_t k = 0; k < n; ++k)
    {
      corners.push_back(
        { vertices[begin + k], vertices[begin + (k + n - 1) % n], vertices[begin + (k + 1) % n] });
    }
  }

  std::map<std::pair<int64_t, int64_t>, int> directed;
  for (const auto& c : corners)
  {
    ++directed[{ c[1], c[0] }];
  }
  for (const auto& [edge, count] : directed)
  {
    report.RepeatedEdges += count > 1;
    const auto reverse = directed.find({ edge.second, edge.first });
    report.UnmatchedEdges += reverse == directed.end();
    report.Edges += edge.first < edge.second || reverse == directed.end();
  }

  // Around a manifold point the (previous -> next) links of its corners form one cycle.
  std::sort(corners.begin(), corners.end());
  std::vector<char> used(numberOfPoints, 0);
  for (size_t begin = 0; begin < corners.size();)
  {
    size_t end = begin;
    while (end < corners.size() && corners[end][0] == corners[begin][0])
    {
      ++end;
    }
    used[corners[begin][0]] = 1;
    std::map<int64_t, int64_t> next;
    for (size_t k = begin; k < end; ++k)
    {
      next[corners[k][1]] = corners[k][2];
    }
    size_t cycle = 0;
    int64_t at = corners[begin][1];
    do
    {
      const auto it = next.find(at);
      if (it == next.end())
      {
        break;
      }
      at = it->second;
      ++cycle;
    } while (at != corners[begin][1] && cycle <= end - begin);
    report.PinchedVertices += cycle != end - begin || next.size() != end - begin;
    begin = end;
  }
  report.Vertices = std::count(used.begin(), used.end(), 1);
  report.UnusedPoints = numberOfPoints - report.Vertices;
  return report;
}

/** Directed edges walked more often one way than the other: 0 for a closed surface, manifold
 * or not (solids meeting along an edge walk it twice each way). */
inline int64_t UnbalancedEdges(
  const std::vector<int64_t>& offsets, const std::vector<int64_t>& vertices)
{
  std::map<std::pair<int64_t, int64_t>, int> walks;
  for (size_t p = 0; p + 1 < offsets.size(); ++p)
  {
    const int64_t begin = offsets[p], end = offsets[p + 1];
    for (int64_t k = begin; k < end; ++k)
    {
      ++walks[{ vertices[k], vertices[k + 1 < end ? k + 1 : begin] }];
    }
  }
  int64_t unbalanced = 0;
  for (const auto& [edge, count] : walks)
  {
    const auto back = walks.find({ edge.second, edge.first });
    unbalanced += back == walks.end() || back->second != count;
  }
  return unbalanced;
}

/** The volume the polygons enclose. */
inline double Volume(const std::vector<double>& points, const std::vector<int64_t>& offsets,
  const std::vector<int64_t>& vertices)
{
  csg::Mesh m;
  m.Points = points;
  m.FacetOffsets = offsets;
  m.FacetVertices = vertices;
  return csg::MeshVolume(m);
}
}

#endif
