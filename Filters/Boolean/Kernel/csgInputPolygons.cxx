// SPDX-License-Identifier: BSD-3-Clause
#include "csgInputPolygons.h"

#include "csgExactTriangulation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>
#include <sstream>

namespace csg
{
Plane FacetPlane(const Vec3* points, const int32_t* ids, int32_t count)
{
  // Newell's normal relative to the first corner, so large offsets do not cost precision.
  Vec3 n;
  const Vec3& o = points[ids[0]];
  for (int32_t k = 1; k + 1 < count; ++k)
  {
    n = n + Cross(points[ids[k]] - o, points[ids[k + 1]] - o);
  }
  Vec3 centroid;
  for (int32_t k = 0; k < count; ++k)
  {
    centroid = centroid + points[ids[k]];
  }
  centroid = (1.0 / count) * centroid;
  Plane plane;
  plane.n = Normalized(n);
  plane.d = -Dot(plane.n, centroid);
  return plane;
}

namespace
{
bool ValidPoint(const Mesh& mesh, int64_t id)
{
  return id >= 0 && id < mesh.GetNumberOfPoints();
}

enum class FacetStatus : uint8_t
{
  TooFewPoints,
  MissingPoint,
  Kept, // planar and convex on the grid, or without area (AbsorbSlivers takes it)
  ToTriangulate
};

/** What the facets of `mesh` are, in parallel; the pass that follows reports errors in order. */
std::vector<FacetStatus> ClassifyFacets(const Mesh& mesh, const GridPoint* grid)
{
  std::vector<FacetStatus> status(mesh.GetNumberOfFacets());
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, mesh.GetNumberOfFacets(), 1024),
    [&](const tbb::blocked_range<int64_t>& r) {
      std::vector<GridPoint> corners;
      for (int64_t f = r.begin(); f < r.end(); ++f)
      {
        const auto begin = mesh.FacetVertices.begin() + mesh.FacetOffsets[f];
        const auto end = mesh.FacetVertices.begin() + mesh.FacetOffsets[f + 1];
        if (end - begin < 3)
        {
          status[f] = FacetStatus::TooFewPoints;
        }
        else if (!std::all_of(begin, end, [&](int64_t id) { return ValidPoint(mesh, id); }))
        {
          status[f] = FacetStatus::MissingPoint;
        }
        else
        {
          corners.clear();
          std::for_each(begin, end, [&](int64_t id) { corners.push_back(grid[id]); });
          const PolygonShape shape =
            ClassifyPolygon(corners.data(), static_cast<int>(corners.size()));
          status[f] = shape == PolygonShape::Convex || shape == PolygonShape::ZeroArea
            ? FacetStatus::Kept
            : FacetStatus::ToTriangulate;
        }
      }
    });
  return status;
}
}

bool WeldOnGrid(const Mesh& mesh, const GridPoint* grid, Mesh& out, std::vector<int64_t>& cells)
{
  const int64_t count = mesh.GetNumberOfPoints();
  auto key = [&](int64_t p) { return std::make_tuple(grid[p].x[0], grid[p].x[1], grid[p].x[2]); };
  std::vector<int64_t> order(count), first(count);
  std::iota(order.begin(), order.end(), int64_t(0));
  std::sort(order.begin(), order.end(),
    [&](int64_t a, int64_t b) { return key(a) != key(b) ? key(a) < key(b) : a < b; });
  // Points the input itself puts at one position (shells touching there) stay apart: only
  // the snap's coincidences are merged.
  auto position = [&](int64_t p) {
    return std::make_tuple(mesh.Points[3 * p], mesh.Points[3 * p + 1], mesh.Points[3 * p + 2]);
  };
  bool coincide = false;
  for (int64_t k = 0; k < count; ++k)
  {
    const bool same = k > 0 && key(order[k]) == key(order[k - 1]) &&
      position(order[k]) != position(first[order[k - 1]]);
    first[order[k]] = same ? first[order[k - 1]] : order[k];
    coincide = coincide || same;
  }
  if (!coincide)
  {
    return false;
  }
  out = Mesh();
  out.Points = mesh.Points;
  std::vector<int64_t> loop;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    loop.clear();
    for (int64_t k = mesh.FacetOffsets[f]; k < mesh.FacetOffsets[f + 1]; ++k)
    {
      const int64_t id = mesh.FacetVertices[k];
      const int64_t welded = id >= 0 && id < count ? first[id] : id; // bad ids stay, refused
      if (loop.empty() || loop.back() != welded)
      {
        loop.push_back(welded);
      }
    }
    while (loop.size() > 1 && loop.front() == loop.back())
    {
      loop.pop_back();
    }
    const bool collapsed = loop.size() < 3 && mesh.FacetOffsets[f + 1] - mesh.FacetOffsets[f] >= 3;
    if (!collapsed)
    {
      out.AddFacet(loop.begin(), loop.end());
      cells.push_back(f);
    }
  }
  return true;
}

std::string CollectFacets(const Mesh& mesh, const std::vector<int64_t>& cells, int m,
  const Vec3* points, const GridPoint* grid, int32_t firstPoint, MeshFacets& out)
{
  std::ostringstream error;
  const std::vector<FacetStatus> status = ClassifyFacets(mesh, grid);
  out.Points.reserve(mesh.FacetVertices.size());
  out.Offsets.reserve(mesh.GetNumberOfFacets() + 1);
  out.InputCells.reserve(mesh.GetNumberOfFacets());
  std::vector<int32_t> loopOffsets, loopPoints, triangles;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t begin = mesh.FacetOffsets[f], count = mesh.FacetOffsets[f + 1] - begin;
    const int64_t cell = cells.empty() ? f : cells[f]; // the input's cell id
    if (status[f] == FacetStatus::TooFewPoints)
    {
      error << "input " << m << " cell " << cell << " has fewer than 3 points";
      return error.str();
    }
    if (status[f] == FacetStatus::MissingPoint)
    {
      const auto corners = mesh.FacetVertices.begin() + begin;
      const int64_t id =
        *std::find_if(corners, corners + count, [&](int64_t i) { return !ValidPoint(mesh, i); });
      error << "input " << m << " cell " << cell << " refers to missing point " << id;
      return error.str();
    }
    auto addFacet = [&](const int32_t* ids, int32_t size) {
      for (int32_t k = 0; k < size; ++k)
      {
        out.Points.push_back(firstPoint + ids[k]);
      }
      out.Offsets.push_back(static_cast<int32_t>(out.Points.size()));
      out.InputCells.push_back(cell);
    };
    loopPoints.assign(
      mesh.FacetVertices.begin() + begin, mesh.FacetVertices.begin() + begin + count);
    if (status[f] == FacetStatus::Kept)
    {
      addFacet(loopPoints.data(), static_cast<int32_t>(count));
      continue;
    }
    if (count == 4 &&
      ClassifyPolygon(std::array<GridPoint, 4>{ grid[loopPoints[0]], grid[loopPoints[1]],
                        grid[loopPoints[2]], grid[loopPoints[3]] }
                        .data(),
        4) == PolygonShape::NotPlanar)
    {
      // A bent quad (OBJ's usual): split at corner 0, as readers do. Neither half lacks area,
      // since three collinear corners would make the quad planar.
      const int32_t halves[6] = { loopPoints[0], loopPoints[1], loopPoints[2], loopPoints[0],
        loopPoints[2], loopPoints[3] };
      addFacet(halves, 3);
      addFacet(halves + 3, 3);
      continue;
    }
    loopOffsets = { 0, static_cast<int32_t>(count) };
    const Plane plane = FacetPlane(points, loopPoints.data(), static_cast<int32_t>(count));
    if (Dot(plane.n, plane.n) < 0.5)
    {
      error << "input " << m << " cell " << cell << " is a self-intersecting polygon (no net area)";
      return error.str();
    }
    // Triangulated on the grid, exactly (the positions, below 2^53 steps, are doubles as they
    // are), projected along the plane's largest coordinate, where the loop turns its way.
    std::vector<Vec3> onGrid(static_cast<size_t>(count));
    std::vector<int32_t> corners(static_cast<size_t>(count));
    for (int64_t k = 0; k < count; ++k)
    {
      const GridPoint& g = grid[loopPoints[k]];
      onGrid[k] =
        Vec3(static_cast<double>(g.x[0]), static_cast<double>(g.x[1]), static_cast<double>(g.x[2]));
      corners[k] = static_cast<int32_t>(k);
    }
    triangles.clear();
    const bool triangulated =
      TriangulateWinding(loopOffsets, corners, onGrid.data(), plane.n, false, false, triangles);
    for (int32_t& corner : triangles)
    {
      corner = loopPoints[corner];
    }
    if (!triangulated || triangles.size() != 3 * static_cast<size_t>(count - 2))
    {
      error << "input " << m << " cell " << cell << " is a self-intersecting polygon";
      return error.str();
    }
    for (size_t t = 0; t < triangles.size(); t += 3)
    {
      addFacet(&triangles[t], 3);
    }
  }
  return std::string();
}
}
