// SPDX-License-Identifier: BSD-3-Clause
#include "csgMeshLeaf.h"

#include "csgExactTriangulation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace csg
{
namespace
{
constexpr int32_t TrianglesPerBVHLeaf = 4;

/** Where the line o + t d is inside the box, clipped to (t0, t1); false when nowhere. */
bool ClipToBox(const Box& box, const Vec3& o, const Vec3& d, double t0, double t1)
{
  for (int i = 0; i < 3; ++i)
  {
    if (d[i] == 0)
    {
      if (o[i] < box.lo[i] || o[i] > box.hi[i])
      {
        return false;
      }
      continue;
    }
    const double tLo = (box.lo[i] - o[i]) / d[i], tHi = (box.hi[i] - o[i]) / d[i];
    t0 = std::max(t0, d[i] > 0 ? tLo : tHi);
    t1 = std::min(t1, d[i] > 0 ? tHi : tLo);
  }
  return t0 <= t1;
}

/** Newell's normal of a polygon: its area vector, whatever the polygon's shape. */
Vec3 PolygonNormal(const std::vector<Vec3>& points, const int64_t* ids, int64_t n)
{
  Vec3 normal;
  for (int64_t i = 0; i < n; ++i)
  {
    normal = normal + Cross(points[ids[i]], points[ids[(i + 1) % n]]);
  }
  return normal;
}
}

std::shared_ptr<const MeshLeaf> MeshLeaf::Make(Mesh polygons, std::string* error)
{
  const auto fail = [error](const std::string& message) {
    if (error)
    {
      *error = message;
    }
    return nullptr;
  };
  const int64_t pointCount = polygons.GetNumberOfPoints();
  const int64_t facetCount = polygons.GetNumberOfFacets();
  if (facetCount < 4)
  {
    return fail("a closed mesh needs at least 4 facets, got " + std::to_string(facetCount));
  }
  if (pointCount > INT32_MAX || polygons.FacetVertices.size() > size_t(INT32_MAX))
  {
    return fail("more than 2^31 points or facet corners");
  }
  for (int64_t i = 0; i < 3 * pointCount; ++i)
  {
    if (!std::isfinite(polygons.Points[i]))
    {
      return fail("point " + std::to_string(i / 3) + " is not finite");
    }
  }
  // Closed: each directed edge once, and its reverse once.
  std::unordered_map<uint64_t, int32_t> directed;
  directed.reserve(polygons.FacetVertices.size());
  const auto key = [](int64_t a, int64_t b) { return (uint64_t(a) << 32) | uint64_t(b); };
  for (int64_t f = 0; f < facetCount; ++f)
  {
    const int64_t begin = polygons.FacetOffsets[f], n = polygons.FacetOffsets[f + 1] - begin;
    const std::string facet = "facet " + std::to_string(f);
    if (n < 3)
    {
      return fail(facet + " has fewer than 3 points");
    }
    for (int64_t i = 0; i < n; ++i)
    {
      const int64_t a = polygons.FacetVertices[begin + i];
      const int64_t b = polygons.FacetVertices[begin + (i + 1) % n];
      if (a < 0 || a >= pointCount || b < 0 || b >= pointCount)
      {
        return fail(
          facet + ": point index out of range (" + std::to_string(pointCount) + " points)");
      }
      if (a == b)
      {
        return fail(facet + " repeats point " + std::to_string(a));
      }
      if (!directed.emplace(key(a, b), 1).second)
      {
        return fail("not closed: edge " + std::to_string(a) + "-" + std::to_string(b) +
          " is used twice in the same direction (facets oriented inconsistently, or more "
          "than two facets at an edge)");
      }
    }
  }
  for (const auto& [edge, count] : directed)
  {
    if (!directed.count((edge << 32) | (edge >> 32)))
    {
      return fail("not closed: edge " + std::to_string(edge >> 32) + "-" +
        std::to_string(edge & 0xffffffffu) + " has no facet on its other side");
    }
  }
  const double volume = MeshVolume(polygons);
  if (!(volume != 0))
  {
    return fail("encloses no volume");
  }
  if (volume < 0)
  {
    for (int64_t f = 0; f < facetCount; ++f)
    {
      std::reverse(polygons.FacetVertices.begin() + polygons.FacetOffsets[f],
        polygons.FacetVertices.begin() + polygons.FacetOffsets[f + 1]);
    }
  }

  auto leaf = std::shared_ptr<MeshLeaf>(new MeshLeaf);
  std::vector<Vec3> points(pointCount);
  for (int64_t i = 0; i < pointCount; ++i)
  {
    points[i] =
      Vec3(polygons.Points[3 * i], polygons.Points[3 * i + 1], polygons.Points[3 * i + 2]);
    leaf->Box_.Add(points[i]);
  }
  std::vector<int32_t> loopOffsets, loop, triangles;
  for (int64_t f = 0; f < facetCount; ++f)
  {
    const int64_t begin = polygons.FacetOffsets[f], n = polygons.FacetOffsets[f + 1] - begin;
    const int64_t* ids = &polygons.FacetVertices[begin];
    triangles.clear();
    if (n == 3)
    {
      triangles.assign(ids, ids + 3);
    }
    else
    {
      loopOffsets = { 0, static_cast<int32_t>(n) };
      loop.assign(ids, ids + n);
      if (!TriangulateWinding(loopOffsets, loop, points.data(), PolygonNormal(points, ids, n),
            false, false, triangles))
      {
        return fail("facet " + std::to_string(f) + " is not a simple polygon");
      }
    }
    leaf->TriangleVertices.insert(leaf->TriangleVertices.end(), triangles.begin(), triangles.end());
    leaf->TriangleFacet.insert(leaf->TriangleFacet.end(), triangles.size() / 3, int32_t(f));
  }
  leaf->Facets = std::move(polygons);
  leaf->BuildBVH();
  return leaf;
}

void MeshLeaf::BuildBVH()
{
  const int32_t count = static_cast<int32_t>(this->TriangleFacet.size());
  std::vector<int32_t> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::vector<Vec3> centroid(count);
  std::vector<Box> bounds(count);
  for (int32_t t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      bounds[t].Add(this->Point(this->TriangleVertices[3 * t + k]));
    }
    centroid[t] = bounds[t].Center();
  }
  // Median splits on the longest side of the centroids' box, children side by side.
  struct Range
  {
    int32_t Node, Begin, End;
  };
  this->Nodes.assign(1, BVHNode());
  std::vector<Range> todo{ { 0, 0, count } };
  while (!todo.empty())
  {
    const Range r = todo.back();
    todo.pop_back();
    Box box, centers;
    for (int32_t i = r.Begin; i < r.End; ++i)
    {
      box.Add(bounds[order[i]]);
      centers.Add(centroid[order[i]]);
    }
    this->Nodes[r.Node].Bounds = box;
    if (r.End - r.Begin <= TrianglesPerBVHLeaf)
    {
      this->Nodes[r.Node].First = r.Begin;
      this->Nodes[r.Node].Count = r.End - r.Begin;
      continue;
    }
    const Vec3 extent = centers.hi - centers.lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
      : extent.y >= extent.z                                      ? 1
                                                                  : 2;
    const int32_t middle = r.Begin + (r.End - r.Begin) / 2;
    std::nth_element(order.begin() + r.Begin, order.begin() + middle, order.begin() + r.End,
      [&](int32_t a, int32_t b) { return centroid[a][axis] < centroid[b][axis]; });
    const int32_t children = static_cast<int32_t>(this->Nodes.size());
    this->Nodes[r.Node].First = children;
    this->Nodes.resize(this->Nodes.size() + 2);
    todo.push_back({ children, r.Begin, middle });
    todo.push_back({ children + 1, middle, r.End });
  }
  std::vector<int32_t> vertices(3 * static_cast<size_t>(count)), facets(count);
  for (int32_t i = 0; i < count; ++i)
  {
    std::copy_n(&this->TriangleVertices[3 * order[i]], 3, &vertices[3 * i]);
    facets[i] = this->TriangleFacet[order[i]];
  }
  this->TriangleVertices = std::move(vertices);
  this->TriangleFacet = std::move(facets);
}

bool MeshLeaf::Contains(const Vec3& p) const
{
  if (!this->Box_.Contains(p))
  {
    return false;
  }
  double solidAngle = 0;
  for (size_t t = 0; t < this->TriangleFacet.size(); ++t)
  {
    const Vec3 a = this->Point(this->TriangleVertices[3 * t]) - p;
    const Vec3 b = this->Point(this->TriangleVertices[3 * t + 1]) - p;
    const Vec3 c = this->Point(this->TriangleVertices[3 * t + 2]) - p;
    const double la = Norm(a), lb = Norm(b), lc = Norm(c);
    // Van Oosterom and Strackee's formula for the solid angle of a triangle.
    solidAngle += 2 *
      std::atan2(
        Dot(a, Cross(b, c)), la * lb * lc + Dot(a, b) * lc + Dot(b, c) * la + Dot(c, a) * lb);
  }
  return std::lround(solidAngle / (4 * M_PI)) > 0;
}

bool MeshLeaf::FirstCrossing(const Vec3& o, const Vec3& d, double tMin, Crossing& crossing) const
{
  double best = std::numeric_limits<double>::infinity();
  int32_t hit = -1;
  int32_t stack[64];
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0)
  {
    const BVHNode& node = this->Nodes[stack[--depth]];
    if (!ClipToBox(node.Bounds, o, d, tMin, best))
    {
      continue;
    }
    if (node.Count == 0)
    {
      stack[depth++] = node.First;
      stack[depth++] = node.First + 1;
      continue;
    }
    for (int32_t t = node.First; t < node.First + node.Count; ++t)
    {
      // Moller and Trumbore, edges included so that a ray through an edge cannot slip by.
      const Vec3 a = this->Point(this->TriangleVertices[3 * t]);
      const Vec3 e1 = this->Point(this->TriangleVertices[3 * t + 1]) - a;
      const Vec3 e2 = this->Point(this->TriangleVertices[3 * t + 2]) - a;
      const Vec3 p = Cross(d, e2);
      const double det = Dot(e1, p);
      if (det == 0)
      {
        continue;
      }
      const Vec3 s = o - a;
      const double u = Dot(s, p) / det;
      const Vec3 q = Cross(s, e1);
      const double v = Dot(d, q) / det;
      const double tHit = Dot(e2, q) / det;
      if (u >= 0 && v >= 0 && u + v <= 1 && tHit > tMin && tHit < best)
      {
        best = tHit;
        hit = t;
      }
    }
  }
  if (hit < 0)
  {
    return false;
  }
  const Vec3 a = this->Point(this->TriangleVertices[3 * hit]);
  const Vec3 n = Cross(this->Point(this->TriangleVertices[3 * hit + 1]) - a,
    this->Point(this->TriangleVertices[3 * hit + 2]) - a);
  crossing.T = best;
  crossing.Normal = Normalized(n);
  crossing.Facet = this->TriangleFacet[hit];
  crossing.Enter = Dot(d, n) < 0;
  return true;
}
}
