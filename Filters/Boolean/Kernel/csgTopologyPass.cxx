// SPDX-License-Identifier: BSD-3-Clause
#include "csgTopologyPass.h"

#include "csgInputPolygons.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace csg
{
namespace
{
/** Whether the corners of facet f are collinear on the grid (repeated positions included). */
bool WithoutArea(const Topology& t, const int32_t* loop, size_t size)
{
  thread_local std::vector<GridPoint> corners;
  corners.clear();
  for (size_t k = 0; k < size; ++k)
  {
    corners.push_back(t.GridPoints[loop[k]]);
  }
  return ClassifyPolygon(corners.data(), static_cast<int>(size)) == PolygonShape::ZeroArea;
}

/**
 * A polygon without area (collinear corners on the grid, repeated positions among them: a
 * zero-area triangle of an input, or what a boolean's output keeps where its inputs were
 * degenerate) has no plane. It is removed, and each facet across one of its edges takes in
 * its corners on that edge, which are then straight corners: the surface and its closedness
 * are unchanged, and every facet left has a plane.
 */
void AbsorbSlivers(Topology& t)
{
  const int32_t count = t.GetNumberOfFacets();
  auto difference = [&](int32_t a, int32_t b, int i) {
    return static_cast<Int128>(t.GridPoints[a].x[i]) - t.GridPoints[b].x[i];
  };
  // (a - o).(b - o), exact on the grid.
  auto dot = [&](int32_t o, int32_t a, int32_t b) {
    return difference(a, o, 0) * difference(b, o, 0) + difference(a, o, 1) * difference(b, o, 1) +
      difference(a, o, 2) * difference(b, o, 2);
  };
  std::vector<uint8_t> sliver(count, 0);
  tbb::parallel_for(
    tbb::blocked_range<int32_t>(0, count, 4096), [&](const tbb::blocked_range<int32_t>& r) {
      for (int32_t f = r.begin(); f < r.end(); ++f)
      {
        sliver[f] = WithoutArea(t, &t.FacetPoints[t.Begin(f)], t.Size(f));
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
    if (removed[f] || !WithoutArea(t, loop.data(), n))
    {
      continue;
    }
    // The loop walks its line back and forth, so it crosses each piece of the line between
    // its points as often one way as the other. Each edge a -> b is walked b -> a by the facet
    // across, which takes in the loop's points strictly between b and a, in order: then the
    // facets across walk each piece as often each way, and the loop can go.
    // An edge the loop walks both ways (a spike) has no facet across: it cancels itself.
    std::vector<int32_t> across(n);
    bool closed = true;
    for (size_t e = 0; e < n && closed; ++e)
    {
      const auto found = owner.find({ loop[(e + 1) % n], loop[e] });
      closed = found != owner.end() && (found->second == f || !removed[found->second]);
      across[e] = closed ? found->second : -1;
    }
    if (!closed)
    {
      continue; // not closed there: the checks below report it
    }
    for (size_t e = 0; e < n; ++e)
    {
      owner.erase({ loop[e], loop[(e + 1) % n] });
    }
    for (size_t e = 0; e < n; ++e)
    {
      const int32_t from = loop[(e + 1) % n], to = loop[e], g = across[e];
      if (g == f)
      {
        continue;
      }
      std::vector<int32_t> between;
      for (int32_t p : loop)
      {
        if (dot(from, p, to) > 0 && dot(to, p, from) > 0 &&
          std::find(between.begin(), between.end(), p) == between.end())
        {
          between.push_back(p);
        }
      }
      std::sort(between.begin(), between.end(),
        [&](int32_t x, int32_t y) { return dot(from, x, to) < dot(from, y, to); });
      std::vector<int32_t>& into = loops[g];
      for (size_t k = 0; k < into.size(); ++k)
      {
        if (into[k] == from && into[(k + 1) % into.size()] == to)
        {
          into.insert(
            into.begin() + static_cast<std::ptrdiff_t>(k + 1), between.begin(), between.end());
          break;
        }
      }
      owner.erase({ from, to });
      int32_t previous = from;
      for (int32_t p : between)
      {
        owner[{ previous, p }] = g;
        previous = p;
      }
      owner[{ previous, to }] = g;
      work.push_back(g); // it may be a sliver itself, now longer
    }
    removed[f] = 1;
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

/**
 * A non-manifold edge of one input, walked k times each way (solids of one input that touch
 * along it, as booleans leave them): the facets around it, in angular order about the edge,
 * are paired across the wedges inside the solid, so each sheet through the edge stays a
 * manifold sheet of its own.
 */
void PairAroundEdge(
  Topology& t, DirectedEdge* uses, size_t count, const std::vector<int32_t>& slotFacet)
{
  // The facet lies to the left of the direction it walks the edge in, seen from outside:
  // it leaves the edge along n x (b - a), or its reverse.
  std::vector<const IntPlane*> planes(count);
  std::vector<uint8_t> forward(count);
  for (size_t k = 0; k < count; ++k)
  {
    planes[k] = &t.IntPlanes[slotFacet[uses[k].slot]];
    forward[k] = uses[k].forward;
  }
  const std::vector<size_t> order =
    OrderAboutEdge(t.GridPoints[uses[0].lo], t.GridPoints[uses[0].hi], planes, forward);
  // Turning about the axis, the wedge after a facet is inside when its normal points back,
  // which is where it walks the edge b -> a: n . (axis x (n x axis)) >= 0.
  const size_t first = uses[order[0]].forward ? 1 : 0;
  for (size_t k = first; k < first + count; k += 2)
  {
    const DirectedEdge& x = uses[order[k % count]];
    const DirectedEdge& y = uses[order[(k + 1) % count]];
    t.FacetNeighbors[x.slot] = slotFacet[y.slot];
    t.FacetNeighbors[y.slot] = slotFacet[x.slot];
  }
}

/**
 * Edge adjacency of input `m` (points [firstPoint, endPoint)): each undirected edge used
 * exactly twice, once in each direction. The edges are ordered by (lo, hi, slot): a counting
 * sort on lo, then a sort of each point's few.
 */
std::string LinkEdges(
  Topology& t, int m, int32_t firstPoint, int32_t endPoint, const std::vector<int32_t>& slotFacet)
{
  const int32_t firstFacet = t.MeshFacetBegin[m], endFacet = t.MeshFacetBegin[m + 1];
  const int32_t firstSlot = t.Begin(firstFacet), endSlot = t.Begin(endFacet);
  std::vector<int32_t> group(endPoint - firstPoint + 1, 0); // edges by lo: offsets
  for (int32_t f = firstFacet; f < endFacet; ++f)
  {
    for (int32_t s = t.Begin(f); s < t.End(f); ++s)
    {
      ++group[std::min(t.FacetPoints[s], t.SlotEnd(f, s)) - firstPoint + 1];
    }
  }
  for (size_t p = 1; p < group.size(); ++p)
  {
    group[p] += group[p - 1];
  }
  std::vector<DirectedEdge> edges(endSlot - firstSlot);
  std::vector<int32_t> place(group.begin(), group.end() - 1);
  for (int32_t f = firstFacet; f < endFacet; ++f)
  {
    for (int32_t s = t.Begin(f); s < t.End(f); ++s)
    {
      const int32_t a = t.FacetPoints[s], b = t.SlotEnd(f, s);
      edges[place[std::min(a, b) - firstPoint]++] = { std::min(a, b), std::max(a, b), s, a < b };
    }
  }
  for (size_t p = 0; p + 1 < group.size(); ++p)
  {
    std::sort(edges.begin() + group[p], edges.begin() + group[p + 1],
      [](const DirectedEdge& x, const DirectedEdge& y) {
        return x.hi != y.hi ? x.hi < y.hi : x.slot < y.slot;
      });
  }
  for (size_t e = 0; e < edges.size();)
  {
    size_t same = e + 1;
    while (same < edges.size() && edges[same].lo == edges[e].lo && edges[same].hi == edges[e].hi)
    {
      ++same;
    }
    if (edges[e].lo == edges[e].hi)
    {
      return "input " + std::to_string(m) + " has a repeated point in a cell";
    }
    if (same - e > 2 &&
      2 *
          static_cast<size_t>(std::count_if(edges.begin() + e, edges.begin() + same,
            [](const DirectedEdge& x) { return x.forward; })) ==
        same - e)
    {
      PairAroundEdge(t, &edges[e], same - e, slotFacet);
      e = same;
      continue;
    }
    if (same - e != 2 || edges[e].forward == edges[e + 1].forward)
    {
      const int64_t lo = edges[e].lo - firstPoint, hi = edges[e].hi - firstPoint;
      const size_t uses = same - e;
      const size_t forward = static_cast<size_t>(std::count_if(
        edges.begin() + e, edges.begin() + same, [](const DirectedEdge& x) { return x.forward; }));
      std::ostringstream error;
      error << "input " << m;
      if (uses == 1)
      {
        error << " is not closed: the edge between points " << lo << " and " << hi
              << " is used by facet " << t.FacetInputCell[slotFacet[edges[e].slot]] << " only";
      }
      else if (uses == 2)
      {
        error << " is not consistently oriented: facets "
              << t.FacetInputCell[slotFacet[edges[e].slot]] << " and "
              << t.FacetInputCell[slotFacet[edges[e + 1].slot]]
              << " both walk the edge between points " << lo << " and " << hi
              << " in the same direction";
      }
      else
      {
        error << " is not manifold: the edge between points " << lo << " and " << hi
              << " is used by " << uses << " facets, " << forward << " of them from " << lo
              << " to " << hi;
      }
      return error.str();
    }
    t.FacetNeighbors[edges[e].slot] = slotFacet[edges[e + 1].slot];
    t.FacetNeighbors[edges[e + 1].slot] = slotFacet[edges[e].slot];
    e = same;
  }
  return std::string();
}

/** Vertex-facet incidence of input `m` by counting sort: its points' incidences start where
 * its facets' corners do (each corner is one incidence), so no input touches another's
 * offsets (the one at firstPoint is the previous input's end). */
void LinkPointFacets(Topology& t, int m, int32_t firstPoint, int32_t endPoint)
{
  const int32_t firstFacet = t.MeshFacetBegin[m], endFacet = t.MeshFacetBegin[m + 1];
  int32_t* offsets = t.PointFacetOffsets.data();
  for (int32_t s = t.Begin(firstFacet); s < t.Begin(endFacet); ++s)
  {
    ++offsets[t.FacetPoints[s] + 1];
  }
  std::vector<int32_t> fill(endPoint - firstPoint);
  int32_t running = t.Begin(firstFacet);
  for (int32_t p = firstPoint; p < endPoint; ++p)
  {
    fill[p - firstPoint] = running;
    running += offsets[p + 1];
    offsets[p + 1] = running;
  }
  for (int32_t f = firstFacet; f < endFacet; ++f)
  {
    for (int32_t s = t.Begin(f); s < t.End(f); ++s)
    {
      t.PointFacets[fill[t.FacetPoints[s] - firstPoint]++] = f;
    }
  }
}

/** Each facet's plane through its first corner and the first two after it that span one: a
 * convex facet turns its way at every corner, so the plane faces out of the solid. */
void ExactPlanes(Topology& t)
{
  t.IntPlanes.resize(t.GetNumberOfFacets());
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, t.GetNumberOfFacets(), 4096),
    [&](const tbb::blocked_range<int32_t>& r) {
      for (int32_t f = r.begin(); f < r.end(); ++f)
      {
        const GridPoint& o = t.GridPoints[t.FacetPoints[t.Begin(f)]];
        IntPlane& plane = t.IntPlanes[f];
        for (int32_t s = t.Begin(f) + 1; s + 1 < t.End(f) && plane.Degenerate(); ++s)
        {
          plane = PlaneThrough(
            o, t.GridPoints[t.FacetPoints[s]], t.GridPoints[t.FacetPoints[s + 1]], t.FacetMesh[f]);
        }
      }
    });
}

/** Why input m (or one of its cells, `what`) is refused: the joint box's grid flattens it (the
 * step follows the joint box, so an input far smaller than another can vanish). */
std::string Flattened(const Topology& t, int m, const std::string& what, const Box& joint,
  const std::vector<Box>& inputs, const std::string& more)
{
  const auto span = [](const Box& b) {
    return std::max({ b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z });
  };
  std::ostringstream message;
  message << "input " << m << (what.empty() ? "" : " " + what)
          << " has no area on the inputs' common grid (step "
          << std::ldexp(1.0, -t.Grid.GetExponent()) << ", for a joint span of " << span(joint)
          << "; input " << m << " spans " << span(inputs[m]) << ")" << more;
  return message.str();
}

/** The first error in input order, or an empty string. */
std::string FirstError(const std::vector<std::string>& errors)
{
  const auto it =
    std::find_if(errors.begin(), errors.end(), [](const std::string& e) { return !e.empty(); });
  return it == errors.end() ? std::string() : *it;
}
}

std::string BuildTopology(const std::vector<Mesh>& inputs, Topology& topology)
{
  const int n = static_cast<int>(inputs.size());
  topology = Topology();
  topology.NumberOfMeshes = n;
  if (n == 0)
  {
    return "no input mesh";
  }
  // Every stage runs over the inputs in parallel (points, facets and edges of one input never
  // refer to another's) and reports the first error in input order.
  std::vector<std::string> errors(n);

  // Points, validated, in the input frame.
  std::vector<int32_t> pointBegin(n + 1, 0);
  for (int m = 0; m < n; ++m)
  {
    pointBegin[m + 1] = pointBegin[m] + static_cast<int32_t>(inputs[m].GetNumberOfPoints());
  }
  topology.OriginalPoints.resize(pointBegin[n]);
  topology.PointMesh.resize(pointBegin[n]);
  std::vector<Box> bounds(n);
  tbb::parallel_for(0, n, [&](int m) {
    const Mesh& mesh = inputs[m];
    if (mesh.GetNumberOfFacets() <= 0 || mesh.GetNumberOfPoints() == 0)
    {
      errors[m] = "input " + std::to_string(m) + " is empty";
      return;
    }
    for (int64_t p = 0; p < mesh.GetNumberOfPoints(); ++p)
    {
      const Vec3 q(&mesh.Points[3 * p]);
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      {
        errors[m] = "input " + std::to_string(m) + " point " + std::to_string(p) +
          " has a non-finite coordinate";
        return;
      }
      topology.OriginalPoints[pointBegin[m] + p] = q;
      topology.PointMesh[pointBegin[m] + p] = m;
      bounds[m].Add(q);
    }
  });
  std::string error = FirstError(errors);
  if (!error.empty())
  {
    return error;
  }
  Box inputBounds;
  for (const Box& b : bounds)
  {
    inputBounds.Add(b);
  }
  // One snap to the grid of the joint box: the exact tests from here on are on these points.
  topology.Grid = SnapGrid::Fit(inputBounds);
  topology.GridPoints.resize(topology.OriginalPoints.size());
  tbb::parallel_for(0, n, [&](int m) {
    for (int32_t p = pointBegin[m]; p < pointBegin[m + 1]; ++p)
    {
      topology.GridPoints[p] = topology.Grid.Snap(topology.OriginalPoints[p]);
      topology.OriginalPoints[p] = topology.Grid.ToWorld(topology.GridPoints[p]);
    }
  });
  const std::vector<Box> worldBounds = bounds; // for the message of an input the grid flattens
  topology.Points.resize(topology.OriginalPoints.size());
  tbb::parallel_for(0, n, [&](int m) {
    bounds[m] = Box();
    for (int32_t p = pointBegin[m]; p < pointBegin[m + 1]; ++p)
    {
      const GridPoint& q = topology.GridPoints[p];
      topology.Points[p] =
        Vec3(static_cast<double>(q.x[0]), static_cast<double>(q.x[1]), static_cast<double>(q.x[2]));
      bounds[m].Add(topology.Points[p]);
    }
  });
  for (const Box& b : bounds)
  {
    topology.Bounds.Add(b);
  }

  // Facets, then concatenated in input order.
  std::vector<MeshFacets> facetsOf(n);
  std::vector<int64_t> collapsed(n, 0); // facets the weld took away, per input
  tbb::parallel_for(0, n, [&](int m) {
    const GridPoint* grid = topology.GridPoints.data() + pointBegin[m];
    Mesh welded;
    std::vector<int64_t> cells;
    const bool weld = WeldOnGrid(inputs[m], grid, welded, cells);
    collapsed[m] = weld ? inputs[m].GetNumberOfFacets() - welded.GetNumberOfFacets() : 0;
    errors[m] = CollectFacets(weld ? welded : inputs[m], cells, m,
      topology.OriginalPoints.data() + pointBegin[m], grid, pointBegin[m], facetsOf[m]);
  });
  error = FirstError(errors);
  if (!error.empty())
  {
    return error;
  }
  for (int m = 0; m < n; ++m)
  {
    // Fewer than a tetrahedron's: the snap merged the input's points away.
    if (collapsed[m] > 0 && facetsOf[m].InputCells.size() < 4)
    {
      return Flattened(topology, m, "", inputBounds, worldBounds, "");
    }
  }
  std::vector<size_t> facetBegin(n + 1, 0), cornerBegin(n + 1, 0);
  for (int m = 0; m < n; ++m)
  {
    facetBegin[m + 1] = facetBegin[m] + facetsOf[m].InputCells.size();
    cornerBegin[m + 1] = cornerBegin[m] + facetsOf[m].Points.size();
  }
  if (cornerBegin[n] >= static_cast<size_t>(INT32_MAX))
  {
    return "too many facets";
  }
  topology.FacetPoints.resize(cornerBegin[n]);
  topology.FacetOffsets.resize(facetBegin[n] + 1);
  topology.FacetMesh.resize(facetBegin[n]);
  topology.FacetInputCell.resize(facetBegin[n]);
  topology.MeshFacetBegin.assign(facetBegin.begin(), facetBegin.end());
  tbb::parallel_for(0, n, [&](int m) {
    MeshFacets& own = facetsOf[m];
    std::copy(own.Points.begin(), own.Points.end(), topology.FacetPoints.begin() + cornerBegin[m]);
    std::copy(own.InputCells.begin(), own.InputCells.end(),
      topology.FacetInputCell.begin() + facetBegin[m]);
    std::fill(topology.FacetMesh.begin() + facetBegin[m],
      topology.FacetMesh.begin() + facetBegin[m + 1], m);
    for (size_t f = 1; f < own.Offsets.size(); ++f)
    {
      topology.FacetOffsets[facetBegin[m] + f] =
        static_cast<int32_t>(cornerBegin[m]) + own.Offsets[f];
    }
    own = MeshFacets();
  });
  AbsorbSlivers(topology);
  const int32_t facets = topology.GetNumberOfFacets();

  // Planes and bounds, in parallel; a facet without area has no orientation to classify with.
  topology.Planes.resize(facets);
  topology.FacetBounds.resize(facets);
  std::vector<int32_t> slotFacet(topology.FacetPoints.size());
  std::vector<uint8_t> degenerate(facets, 0);
  tbb::parallel_for(
    tbb::blocked_range<int32_t>(0, facets, 4096), [&](const tbb::blocked_range<int32_t>& r) {
      for (int32_t f = r.begin(); f < r.end(); ++f)
      {
        const int32_t* ids = &topology.FacetPoints[topology.Begin(f)];
        const int32_t size = topology.Size(f);
        topology.Planes[f] = FacetPlane(topology.Points.data(), ids, size);
        degenerate[f] = WithoutArea(topology, ids, size);
        for (int32_t k = 0; k < size; ++k)
        {
          topology.FacetBounds[f].Add(topology.Points[ids[k]]);
        }
        std::fill(slotFacet.begin() + topology.Begin(f), slotFacet.begin() + topology.End(f), f);
      }
    });
  const auto first = std::find(degenerate.begin(), degenerate.end(), 1);
  if (first != degenerate.end())
  {
    const int32_t f = static_cast<int32_t>(first - degenerate.begin());
    return Flattened(topology, topology.FacetMesh[f],
      "cell " + std::to_string(topology.FacetInputCell[f]), inputBounds, worldBounds,
      ", and no neighbour can take its corners in");
  }

  ExactPlanes(topology);

  // Edge adjacency and vertex-facet incidence.
  topology.FacetNeighbors.assign(topology.FacetPoints.size(), -1);
  topology.PointFacetOffsets.assign(topology.Points.size() + 1, 0);
  topology.PointFacets.resize(topology.FacetPoints.size());
  tbb::parallel_for(0, n, [&](int m) {
    errors[m] = LinkEdges(topology, m, pointBegin[m], pointBegin[m + 1], slotFacet);
    LinkPointFacets(topology, m, pointBegin[m], pointBegin[m + 1]);
  });
  error = FirstError(errors);
  if (error.empty())
  {
    topology.Winding.Build(topology);
  }
  return error;
}
}
