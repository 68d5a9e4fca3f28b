// SPDX-License-Identifier: BSD-3-Clause
#include "csgTopologyPass.h"

#include "csgTessellation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace csg
{
namespace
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

// Planar within round-off and every corner turning the same way (collinear corners allowed).
bool IsPlanarConvex(const Vec3* points, const std::vector<int32_t>& loop)
{
  const int32_t count = static_cast<int32_t>(loop.size());
  const Plane plane = FacetPlane(points, loop.data(), count);
  Box box;
  for (int32_t id : loop)
  {
    box.Add(points[id]);
  }
  const double tolerance = 1e-12 * box.Diagonal();
  for (int32_t k = 0; k < count; ++k)
  {
    const Vec3& a = points[loop[k]];
    const Vec3& b = points[loop[(k + 1) % count]];
    const Vec3& c = points[loop[(k + 2) % count]];
    if (std::fabs(plane.Eval(a)) > tolerance || Dot(Cross(b - a, c - b), plane.n) < -tolerance * Norm(b - a))
    {
      return false;
    }
  }
  return true;
}

bool ValidPoint(const Mesh& mesh, int64_t id)
{
  return id >= 0 && id < mesh.GetNumberOfPoints();
}

enum class FacetStatus : uint8_t
{
  TooFewPoints,
  MissingPoint,
  Convex,        // a triangle, or planar and convex: kept as it is
  ToTriangulate
};

/** What the facets of `mesh` are, in parallel; the pass that follows reports errors in order. */
std::vector<FacetStatus> ClassifyFacets(const Mesh& mesh, const Vec3* points)
{
  std::vector<FacetStatus> status(mesh.GetNumberOfFacets());
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, mesh.GetNumberOfFacets(), 1024),
    [&](const tbb::blocked_range<int64_t>& r) {
      std::vector<int32_t> loop;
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
          loop.assign(begin, end);
          const bool convex = loop.size() == 3 || IsPlanarConvex(points, loop);
          status[f] = convex ? FacetStatus::Convex : FacetStatus::ToTriangulate;
        }
      }
    });
  return status;
}

/** The triangles tile the polygon: each turns the polygon's way and their areas add up to its
 * area, which fails for a loop that crosses itself. */
bool CoversPolygon(const Vec3* points, const std::vector<int32_t>& loop,
  const std::vector<int32_t>& triangles, const Vec3& normal)
{
  Vec3 twiceArea;
  for (size_t k = 1; k + 1 < loop.size(); ++k)
  {
    twiceArea = twiceArea + Cross(points[loop[k]] - points[loop[0]], points[loop[k + 1]] - points[loop[0]]);
  }
  double sum = 0;
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    const Vec3& a = points[triangles[t]];
    const double doubled = Dot(Cross(points[triangles[t + 1]] - a, points[triangles[t + 2]] - a), normal);
    if (doubled < 0)
    {
      return false;
    }
    sum += doubled;
  }
  const double polygon = Dot(twiceArea, normal);
  return std::fabs(sum - polygon) <= 1e-9 * polygon;
}

/**
 * A triangle without area (three collinear corners: what a boolean's output keeps where its
 * inputs were degenerate) has no plane. It is removed and its middle corner inserted into the
 * facet across its long edge, which then has a straight corner: the surface and its closedness
 * are unchanged, and every facet left has a plane.
 */
void AbsorbSlivers(Topology& t)
{
  const int32_t count = t.GetNumberOfFacets();
  auto at = [&](int32_t id) -> const Vec3& { return t.OriginalPoints[id]; };
  // Without area: Newell's normal vanishes next to the longest edge.
  auto collinear = [&](const int32_t* loop, size_t size) {
    Vec3 n;
    double longest = 0;
    for (size_t k = 0; k < size; ++k)
    {
      const Vec3 d = at(loop[(k + 1) % size]) - at(loop[k]);
      longest = std::max(longest, Dot(d, d));
      if (k > 0 && k + 1 < size)
      {
        n = n + Cross(at(loop[k]) - at(loop[0]), at(loop[k + 1]) - at(loop[0]));
      }
    }
    return Norm(n) <= 1e-12 * longest;
  };
  std::vector<uint8_t> sliver(count, 0);
  tbb::parallel_for(
    tbb::blocked_range<int32_t>(0, count, 4096), [&](const tbb::blocked_range<int32_t>& r) {
      for (int32_t f = r.begin(); f < r.end(); ++f)
      {
        sliver[f] = collinear(&t.FacetPoints[t.Begin(f)], t.Size(f));
      }
    });
  std::vector<int32_t> work;
  for (int32_t f = 0; f < count; ++f)
  {
    if (sliver[f])
    {
      work.push_back(f);
    }
  }
  if (work.empty())
  {
    return;
  }
  std::vector<std::vector<int32_t>> loops(count);
  for (int32_t f = 0; f < count; ++f)
  {
    loops[f].assign(t.FacetPoints.begin() + t.Begin(f), t.FacetPoints.begin() + t.End(f));
  }
  std::map<std::pair<int32_t, int32_t>, int32_t> owner; // directed edge -> facet
  for (int32_t f = 0; f < count; ++f)
  {
    for (size_t k = 0; k < loops[f].size(); ++k)
    {
      owner[{ loops[f][k], loops[f][(k + 1) % loops[f].size()] }] = f;
    }
  }
  std::vector<uint8_t> removed(count, 0);
  for (size_t i = 0; i < work.size(); ++i)
  {
    const int32_t f = work[i];
    const std::vector<int32_t> loop = loops[f];
    const size_t n = loop.size();
    if (removed[f] || !collinear(loop.data(), n))
    {
      continue;
    }
    // The loop runs from one end of its line to the other along one edge u -> w and comes
    // back through the others: that long edge is shared with the facet that absorbs them.
    size_t k = 0;
    double longest = -1, total = 0;
    for (size_t e = 0; e < n; ++e)
    {
      const double length = Norm(at(loop[(e + 1) % n]) - at(loop[e]));
      total += length;
      if (length > longest)
      {
        longest = length;
        k = e;
      }
    }
    const int32_t u = loop[k], w = loop[(k + 1) % n];
    const auto across = owner.find({ w, u });
    if (!(longest >= 0.5 * total * (1 - 1e-9)) || across == owner.end() || across->second == f ||
      removed[across->second])
    {
      continue; // points on both sides, or not closed there: the checks below report it
    }
    const int32_t g = across->second;
    std::vector<int32_t> path; // w's successors up to u, exclusive
    for (size_t e = 2; e < n; ++e)
    {
      path.push_back(loop[(k + e) % n]);
    }
    std::vector<int32_t>& into = loops[g];
    into.insert(std::find(into.begin(), into.end(), u), path.begin(), path.end()); // w, path, u
    int32_t previous = w;
    for (int32_t p : path)
    {
      owner[{ previous, p }] = g;
      previous = p;
    }
    owner[{ previous, u }] = g;
    owner.erase({ u, w });
    owner.erase({ w, u });
    removed[f] = 1;
    work.push_back(g); // it may be a sliver itself, now longer
  }
  Topology repaired;
  repaired.FacetOffsets.assign(1, 0);
  repaired.MeshFacetBegin.assign(1, 0);
  for (int m = 0; m < t.NumberOfMeshes; ++m)
  {
    for (int32_t f = t.MeshFacetBegin[m]; f < t.MeshFacetBegin[m + 1]; ++f)
    {
      if (!removed[f])
      {
        repaired.FacetPoints.insert(repaired.FacetPoints.end(), loops[f].begin(), loops[f].end());
        repaired.FacetOffsets.push_back(static_cast<int32_t>(repaired.FacetPoints.size()));
        repaired.FacetMesh.push_back(m);
        repaired.FacetInputCell.push_back(t.FacetInputCell[f]);
      }
    }
    repaired.MeshFacetBegin.push_back(repaired.GetNumberOfFacets());
  }
  t.FacetPoints.swap(repaired.FacetPoints);
  t.FacetOffsets.swap(repaired.FacetOffsets);
  t.FacetMesh.swap(repaired.FacetMesh);
  t.FacetInputCell.swap(repaired.FacetInputCell);
  t.MeshFacetBegin.swap(repaired.MeshFacetBegin);
}

struct DirectedEdge
{
  int32_t lo, hi; // point ids, lo < hi
  int32_t slot;   // the facet corner that starts the edge
  bool forward;   // goes lo -> hi
};
}

std::string BuildTopology(const std::vector<Mesh>& inputs, bool jitter, uint64_t seed,
  Topology& topology, Jitter& transform)
{
  std::ostringstream error;
  const int n = static_cast<int>(inputs.size());
  topology = Topology();
  topology.NumberOfMeshes = n;
  if (n == 0)
  {
    return "no input mesh";
  }

  // Points, validated, in the input frame.
  Box inputBounds;
  std::vector<int32_t> pointBegin(n + 1, 0);
  size_t pointCount = 0;
  for (const Mesh& mesh : inputs)
  {
    pointCount += mesh.GetNumberOfPoints();
  }
  topology.OriginalPoints.reserve(pointCount);
  topology.PointMesh.reserve(pointCount);
  for (int m = 0; m < n; ++m)
  {
    const Mesh& mesh = inputs[m];
    if (mesh.GetNumberOfFacets() <= 0 || mesh.GetNumberOfPoints() == 0)
    {
      error << "input " << m << " is empty";
      return error.str();
    }
    for (int64_t p = 0; p < mesh.GetNumberOfPoints(); ++p)
    {
      const Vec3 q(&mesh.Points[3 * p]);
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      {
        error << "input " << m << " point " << p << " has a non-finite coordinate";
        return error.str();
      }
      topology.OriginalPoints.push_back(q);
      topology.PointMesh.push_back(m);
      inputBounds.Add(q);
    }
    pointBegin[m + 1] = static_cast<int32_t>(topology.OriginalPoints.size());
  }
  transform = MakeJitter(jitter, seed, n, inputBounds);
  topology.Points.resize(topology.OriginalPoints.size());
  for (size_t p = 0; p < topology.Points.size(); ++p)
  {
    topology.Points[p] = transform.Apply(topology.PointMesh[p], topology.OriginalPoints[p]);
    topology.Bounds.Add(topology.Points[p]);
  }

  // Facets, triangulating those that are not planar and convex.
  Tessellator tessellator;
  std::vector<int32_t> loopOffsets, loopPoints, triangles;
  topology.MeshFacetBegin.assign(1, 0);
  size_t facetCount = 0, cornerCount = 0; // before triangulation: what most inputs keep
  for (const Mesh& mesh : inputs)
  {
    facetCount += mesh.GetNumberOfFacets();
    cornerCount += mesh.FacetVertices.size();
  }
  topology.FacetPoints.reserve(cornerCount);
  topology.FacetOffsets.reserve(facetCount + 1);
  topology.FacetMesh.reserve(facetCount);
  topology.FacetInputCell.reserve(facetCount);
  std::vector<std::vector<FacetStatus>> statuses(n);
  tbb::parallel_for(0, n, [&](int m) {
    statuses[m] = ClassifyFacets(inputs[m], topology.OriginalPoints.data() + pointBegin[m]);
  });
  for (int m = 0; m < n; ++m)
  {
    const Mesh& mesh = inputs[m];
    const std::vector<FacetStatus>& status = statuses[m];
    for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
    {
      const int64_t begin = mesh.FacetOffsets[f], count = mesh.FacetOffsets[f + 1] - begin;
      if (status[f] == FacetStatus::TooFewPoints)
      {
        error << "input " << m << " cell " << f << " has fewer than 3 points";
        return error.str();
      }
      if (status[f] == FacetStatus::MissingPoint)
      {
        const auto corners = mesh.FacetVertices.begin() + begin;
        const int64_t id = *std::find_if(
          corners, corners + count, [&](int64_t i) { return !ValidPoint(mesh, i); });
        error << "input " << m << " cell " << f << " refers to missing point " << id;
        return error.str();
      }
      auto addFacet = [&](const int32_t* ids, int32_t size) {
        for (int32_t k = 0; k < size; ++k)
        {
          topology.FacetPoints.push_back(pointBegin[m] + ids[k]);
        }
        topology.FacetOffsets.push_back(static_cast<int32_t>(topology.FacetPoints.size()));
        topology.FacetMesh.push_back(m);
        topology.FacetInputCell.push_back(f);
      };
      const Vec3* points = topology.OriginalPoints.data() + pointBegin[m];
      loopPoints.assign(
        mesh.FacetVertices.begin() + begin, mesh.FacetVertices.begin() + begin + count);
      if (status[f] == FacetStatus::Convex)
      {
        addFacet(loopPoints.data(), static_cast<int32_t>(count));
        continue;
      }
      loopOffsets = { 0, static_cast<int32_t>(count) };
      const Plane plane = FacetPlane(points, loopPoints.data(), static_cast<int32_t>(count));
      if (Dot(plane.n, plane.n) < 0.5)
      {
        error << "input " << m << " cell " << f << " is degenerate (zero area)";
        return error.str();
      }
      triangles.clear();
      if (!tessellator.Tessellate(loopOffsets, loopPoints, points, plane.n, triangles) ||
        triangles.size() != 3 * static_cast<size_t>(count - 2) ||
        !CoversPolygon(points, loopPoints, triangles, plane.n))
      {
        error << "input " << m << " cell " << f << " is a self-intersecting polygon";
        return error.str();
      }
      for (size_t t = 0; t < triangles.size(); t += 3)
      {
        addFacet(&triangles[t], 3);
      }
    }
    topology.MeshFacetBegin.push_back(topology.GetNumberOfFacets());
  }
  if (topology.FacetPoints.size() >= static_cast<size_t>(INT32_MAX))
  {
    return "too many facets";
  }
  AbsorbSlivers(topology);
  const int32_t facets = topology.GetNumberOfFacets();

  // Planes and bounds, in parallel; a facet without area has no orientation to classify with.
  topology.Planes.resize(facets);
  topology.OriginalPlanes.resize(facets);
  topology.FacetBounds.resize(facets);
  std::vector<uint8_t> degenerate(facets, 0);
  tbb::parallel_for(
    tbb::blocked_range<int32_t>(0, facets, 4096), [&](const tbb::blocked_range<int32_t>& r) {
      for (int32_t f = r.begin(); f < r.end(); ++f)
      {
        const int32_t* ids = &topology.FacetPoints[topology.Begin(f)];
        const int32_t size = topology.Size(f);
        topology.Planes[f] = FacetPlane(topology.Points.data(), ids, size);
        topology.OriginalPlanes[f] = FacetPlane(topology.OriginalPoints.data(), ids, size);
        degenerate[f] = Dot(topology.Planes[f].n, topology.Planes[f].n) < 0.5;
        for (int32_t k = 0; k < size; ++k)
        {
          topology.FacetBounds[f].Add(topology.Points[ids[k]]);
        }
      }
    });
  const auto first = std::find(degenerate.begin(), degenerate.end(), 1);
  if (first != degenerate.end())
  {
    const int32_t f = static_cast<int32_t>(first - degenerate.begin());
    error << "input " << topology.FacetMesh[f] << " cell " << topology.FacetInputCell[f]
          << " is degenerate (zero area)";
    return error.str();
  }

  // Edge adjacency: each undirected edge used exactly twice, once in each direction. The edges
  // are ordered by (lo, hi, slot): a counting sort on lo, then a sort of each point's few.
  const size_t slots = topology.FacetPoints.size();
  std::vector<int32_t> slotFacet(slots);
  std::vector<int32_t> group(topology.Points.size() + 1, 0); // edges by lo: offsets
  for (int32_t f = 0; f < facets; ++f)
  {
    for (int32_t s = topology.Begin(f); s < topology.End(f); ++s)
    {
      ++group[std::min(topology.FacetPoints[s], topology.SlotEnd(f, s)) + 1];
      slotFacet[s] = f;
    }
  }
  for (size_t p = 1; p < group.size(); ++p)
  {
    group[p] += group[p - 1];
  }
  std::vector<DirectedEdge> edges(slots);
  std::vector<int32_t> place(group.begin(), group.end() - 1);
  for (int32_t f = 0; f < facets; ++f)
  {
    for (int32_t s = topology.Begin(f); s < topology.End(f); ++s)
    {
      const int32_t a = topology.FacetPoints[s], b = topology.SlotEnd(f, s);
      edges[place[std::min(a, b)]++] = { std::min(a, b), std::max(a, b), s, a < b };
    }
  }
  for (size_t p = 0; p + 1 < group.size(); ++p)
  {
    std::sort(edges.begin() + group[p], edges.begin() + group[p + 1],
      [](const DirectedEdge& x, const DirectedEdge& y) {
        return x.hi != y.hi ? x.hi < y.hi : x.slot < y.slot;
      });
  }
  topology.FacetNeighbors.assign(topology.FacetPoints.size(), -1);
  for (size_t e = 0; e < edges.size();)
  {
    size_t same = e + 1;
    while (same < edges.size() && edges[same].lo == edges[e].lo && edges[same].hi == edges[e].hi)
    {
      ++same;
    }
    const int m = topology.PointMesh[edges[e].lo];
    if (edges[e].lo == edges[e].hi)
    {
      error << "input " << m << " has a repeated point in a cell";
      return error.str();
    }
    if (same - e != 2 || edges[e].forward == edges[e + 1].forward)
    {
      error << "input " << m << " is not a closed, consistently oriented 2-manifold: edge ("
            << edges[e].lo - pointBegin[m] << ", " << edges[e].hi - pointBegin[m] << ") is used "
            << same - e << " time(s)"
            << (same - e == 2 ? " in the same direction" : "");
      return error.str();
    }
    topology.FacetNeighbors[edges[e].slot] = slotFacet[edges[e + 1].slot];
    topology.FacetNeighbors[edges[e + 1].slot] = slotFacet[edges[e].slot];
    e = same;
  }

  // Vertex-facet incidence by counting sort.
  const size_t points = topology.Points.size();
  topology.PointFacetOffsets.assign(points + 1, 0);
  for (int32_t id : topology.FacetPoints)
  {
    ++topology.PointFacetOffsets[id + 1];
  }
  for (size_t p = 0; p < points; ++p)
  {
    topology.PointFacetOffsets[p + 1] += topology.PointFacetOffsets[p];
  }
  topology.PointFacets.resize(topology.FacetPoints.size());
  std::vector<int32_t> fill(topology.PointFacetOffsets.begin(), topology.PointFacetOffsets.end() - 1);
  for (int32_t f = 0; f < facets; ++f)
  {
    for (int32_t s = topology.Begin(f); s < topology.End(f); ++s)
    {
      topology.PointFacets[fill[topology.FacetPoints[s]]++] = f;
    }
  }
  return std::string();
}
}
