// SPDX-License-Identifier: BSD-3-Clause
#include "csgNaryBoolean.h"

#include "csgCoincidentSheets.h"
#include "csgFacetAssembly.h"
#include "csgInputShells.h"
#include "csgKdExploration.h"
#include "csgProgress.h"
#include "csgResultCheck.h"
#include "csgTopologyPass.h"
#include "csgWeld.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <numeric>

namespace csg
{
namespace
{
double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/** The vertices of all workers in canonical order, each once, and their looplets renumbered
 * and grouped by (facet, orientation) with a counting sort: the output then does not depend
 * on how the work was scheduled (AssembleFacets orders each group). */
void MergeBuffers(const Topology& t, std::vector<ExplorationBuffers>& buffers,
  std::vector<OutputVertex>& vertices, LoopletGroups& groups, int64_t& duplicates)
{
  struct Entry
  {
    const OutputVertex* Vertex;
    int32_t Buffer, Index;
  };
  // Sized up front here and below: vectors grown one element at a time move their contents
  // to fresh pages at each doubling, and first touches of pages cost more than this work.
  size_t total = 0;
  for (const ExplorationBuffers& b : buffers)
  {
    total += b.Vertices.size();
  }
  std::vector<Entry> entries;
  entries.reserve(total);
  for (size_t b = 0; b < buffers.size(); ++b)
  {
    for (size_t v = 0; v < buffers[b].Vertices.size(); ++v)
    {
      entries.push_back(
        { &buffers[b].Vertices[v], static_cast<int32_t>(b), static_cast<int32_t>(v) });
    }
  }
  tbb::parallel_sort(entries.begin(), entries.end(),
    [](const Entry& a, const Entry& b) { return *a.Vertex < *b.Vertex; });
  std::vector<std::vector<int32_t>> renumber(buffers.size());
  for (size_t b = 0; b < buffers.size(); ++b)
  {
    renumber[b].resize(buffers[b].Vertices.size());
  }
  vertices.clear();
  vertices.reserve(entries.size());
  duplicates = 0;
  for (size_t k = 0; k < entries.size(); ++k)
  {
    // The same vertex found in two cells means the cells disagreed on who owns it.
    if (k > 0 && entries[k].Vertex->SameAs(*entries[k - 1].Vertex))
    {
      ++duplicates;
    }
    else
    {
      vertices.push_back(*entries[k].Vertex);
    }
    renumber[entries[k].Buffer][entries[k].Index] = static_cast<int32_t>(vertices.size()) - 1;
  }

  // Key 2 * facet + flipped: counted, offsets by a prefix sum, then every looplet placed.
  std::vector<int64_t> start(2 * static_cast<size_t>(t.GetNumberOfFacets()) + 1, 0);
  for (const ExplorationBuffers& b : buffers)
  {
    for (const Looplet& l : b.Looplets)
    {
      ++start[2 * l.Facet + l.Flipped + 1];
    }
  }
  groups.Offsets.assign(1, 0);
  for (size_t key = 1; key < start.size(); ++key)
  {
    if (start[key] > 0)
    {
      groups.Offsets.push_back(groups.Offsets.back() + start[key]);
    }
    start[key] += start[key - 1];
  }
  groups.Looplets.resize(static_cast<size_t>(start.back()));
  for (size_t b = 0; b < buffers.size(); ++b)
  {
    for (Looplet l : buffers[b].Looplets)
    {
      l.Vertex = renumber[b][l.Vertex];
      groups.Looplets[start[2 * l.Facet + l.Flipped]++] = l;
    }
  }
}

/** Output vertices in the input frame, recomputed from the facets that define them (§6.4.1),
 * which reverts the jitter exactly. Where the input frame is degenerate (inputs sharing planes
 * or vertices), the point is taken at the jittered solution's place on the same edge, or mapped
 * back from the working frame for a third-order vertex; the weld that follows merges what
 * then coincides. */
Vec3 InputFramePosition(const Topology& t, const Jitter& jitter, const OutputVertex& v)
{
  if (v.Order == 1)
  {
    return t.OriginalPoints[v.A];
  }
  if (v.Order == 2)
  {
    const int32_t a = t.FacetPoints[v.B], b = t.SlotEnd(v.A, v.B);
    const int32_t lo = std::min(a, b), hi = std::max(a, b);
    const Vec3 &p = t.OriginalPoints[lo], &q = t.OriginalPoints[hi];
    const double sp = t.OriginalPlanes[v.C].Eval(p), sq = t.OriginalPlanes[v.C].Eval(q);
    double u = sp / (sp - sq);
    if (!std::isfinite(u))
    {
      const Vec3 edge = t.Points[hi] - t.Points[lo];
      u = Dot(v.Position - t.Points[lo], edge) / Dot(edge, edge);
    }
    return p + std::min(1.0, std::max(0.0, u)) * (q - p);
  }
  const Vec3 q = v.Position - jitter.Center - jitter.Translations[t.FacetMesh[v.A]];
  const double(*r)[3] = jitter.Rotation;
  const Vec3 mapped = Vec3(r[0][0] * q.x + r[1][0] * q.y + r[2][0] * q.z,
                        r[0][1] * q.x + r[1][1] * q.y + r[2][1] * q.z,
                        r[0][2] * q.x + r[1][2] * q.y + r[2][2] * q.z) +
    jitter.Center;
  Vec3 x;
  // Far from where the working frame put it means the planes are nearly dependent here.
  const bool solved =
    IntersectPlanes(t.OriginalPlanes[v.A], t.OriginalPlanes[v.B], t.OriginalPlanes[v.C], x);
  return solved && Norm(x - mapped) <= 1e-3 * t.Bounds.Diagonal() ? x : mapped;
}

/** Points closer than `tolerance` merged (Weld), then repeated corners and the polygons that
 * lost their area dropped. Returns the number of merged points. */
int64_t WeldPolygons(OutputPolygons& polygons, double tolerance)
{
  std::vector<uint8_t> keep;
  const int64_t merged = Weld(polygons.Points, polygons.Offsets, polygons.Ids, tolerance, keep);
  if (merged == 0)
  {
    return 0;
  }
  OutputPolygons welded;
  welded.Ids.reserve(polygons.Ids.size());
  welded.Offsets.reserve(polygons.Offsets.size());
  welded.Facet.reserve(polygons.Facet.size());
  welded.Flipped.reserve(polygons.Flipped.size());
  std::vector<int64_t> corners; // of one polygon, repeats dropped
  for (size_t p = 0; p + 1 < polygons.Offsets.size(); ++p)
  {
    if (!keep[p])
    {
      continue;
    }
    const int64_t begin = polygons.Offsets[p], end = polygons.Offsets[p + 1];
    corners.clear();
    for (int64_t k = begin; k < end; ++k)
    {
      if (polygons.Ids[k] != polygons.Ids[k + 1 < end ? k + 1 : begin])
      {
        corners.push_back(polygons.Ids[k]);
      }
    }
    welded.Add(corners.data(), corners.size(), polygons.Facet[p], polygons.Flipped[p]);
  }
  welded.Points = std::move(polygons.Points);
  polygons = std::move(welded);
  return merged;
}

/**
 * The polygons within three rings of the marked `points`: those using one, those using a
 * point of those (a T-junction's long edge ends there), and those around them again, so that
 * a repair there sees every polygon that meets what it may change.
 */
std::vector<uint8_t> NearPoints(const OutputPolygons& p, std::vector<uint8_t> points)
{
  const size_t count = p.Facet.size();
  std::vector<uint8_t> near(count, 0);
  for (int ring = 0; ring < 3; ++ring)
  {
    for (size_t k = 0; k < count; ++k)
    {
      for (int64_t c = p.Offsets[k]; !near[k] && c < p.Offsets[k + 1]; ++c)
      {
        near[k] = points[p.Ids[c]];
      }
    }
    for (size_t k = 0; k < count; ++k)
    {
      for (int64_t c = p.Offsets[k]; near[k] && c < p.Offsets[k + 1]; ++c)
      {
        points[p.Ids[c]] = 1;
      }
    }
  }
  return near;
}

/** The `selected` polygons, moved out of `p` (with its points, to hand back). */
OutputPolygons TakePolygons(OutputPolygons& p, const std::vector<uint8_t>& selected)
{
  OutputPolygons taken, left;
  taken.Points = std::move(p.Points);
  for (size_t k = 0; k < selected.size(); ++k)
  {
    (selected[k] ? taken : left).AddFrom(p, k);
  }
  p = std::move(left);
  return taken;
}

/**
 * Repairs what collapsed. Around flat polygons, two ways: drop them all and split edges at
 * the points that lie on them, or keep those that zip T-junctions shut. Neither always closes
 * the surface; the zipped one is kept only where it leaves fewer edges unmatched, since flat
 * polygons trouble the booleans that take the result further. Only the polygons near flat
 * ones take part in that; T-junctions elsewhere are then closed over the whole result.
 */
void RepairCollapses(OutputPolygons& output, double diagonal, double weldTolerance)
{
  const double tinyArea = 1e-12 * diagonal * diagonal;
  const std::vector<uint8_t> flat = FlatPolygonPoints(output, tinyArea);
  if (flat.empty())
  {
    CloseTJunctions(output, 1e-4 * diagonal, weldTolerance);
    return;
  }
  OutputPolygons near = TakePolygons(output, NearPoints(output, flat));
  OutputPolygons zipped = near;
  DropDanglingSlivers(zipped, tinyArea);
  DropFlatPolygons(near, tinyArea);
  for (OutputPolygons* repair : { &zipped, &near })
  {
    CloseTJunctions(*repair, 1e-4 * diagonal, weldTolerance);
    DropExcessSlivers(*repair, tinyArea);
  }
  OutputPolygons& kept = CountUnmatchedEdges(zipped) < CountUnmatchedEdges(near) ? zipped : near;
  output.Points = std::move(kept.Points);
  for (size_t k = 0; k + 1 < kept.Offsets.size(); ++k)
  {
    output.AddFrom(kept, k);
  }
  CloseTJunctions(output, 1e-4 * diagonal, weldTolerance);
  DropExcessSlivers(output, tinyArea);
}

/**
 * Exact mode: a polygon and the reverse of it over the same points bound nothing and are
 * removed, both. They arise where the perturbation separates two vertices that are one output
 * point: an edge of one input through an edge of another crosses both facets along it, and
 * both facets then have the same infinitesimal sliver at that point, facing opposite ways.
 * Returns the number of polygons removed.
 */
int64_t CancelOppositePolygons(OutputPolygons& polygons)
{
  const size_t count = polygons.Facet.size();
  // Each polygon's corners from its smallest id on, forwards and backwards.
  std::vector<int64_t> forward(polygons.Ids.size()), backward(polygons.Ids.size());
  for (size_t k = 0; k < count; ++k)
  {
    const int64_t begin = polygons.Offsets[k], size = polygons.Offsets[k + 1] - begin;
    const int64_t* ids = &polygons.Ids[begin];
    const int64_t first = std::min_element(ids, ids + size) - ids;
    for (int64_t c = 0; c < size; ++c)
    {
      forward[begin + c] = ids[(first + c) % size];
      backward[begin + c] = ids[(first - c + size) % size];
    }
  }
  auto corners = [&](const std::vector<int64_t>& cycles, size_t k) {
    return std::make_pair(
      cycles.begin() + polygons.Offsets[k], cycles.begin() + polygons.Offsets[k + 1]);
  };
  auto less = [&](
                const std::vector<int64_t>& a, size_t i, const std::vector<int64_t>& b, size_t j) {
    const auto x = corners(a, i), y = corners(b, j);
    return x.second - x.first != y.second - y.first
      ? x.second - x.first < y.second - y.first
      : std::lexicographical_compare(x.first, x.second, y.first, y.second);
  };
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return less(forward, a, forward, b) || (!less(forward, b, forward, a) && a < b);
  });
  std::vector<uint8_t> removed(count, 0);
  int64_t cancelled = 0;
  for (size_t k = 0; k < count; ++k)
  {
    if (removed[k])
    {
      continue;
    }
    // The first polygon not removed whose forward cycle is k's backward one.
    auto at = std::lower_bound(order.begin(), order.end(), k,
      [&](size_t a, size_t key) { return less(forward, a, backward, key); });
    for (; at != order.end() && !less(backward, k, forward, *at); ++at)
    {
      if (!removed[*at] && *at != k)
      {
        removed[*at] = removed[k] = 1;
        cancelled += 2;
        break;
      }
    }
  }
  if (cancelled > 0)
  {
    OutputPolygons kept;
    kept.Points = std::move(polygons.Points);
    for (size_t k = 0; k < count; ++k)
    {
      if (!removed[k])
      {
        kept.AddFrom(polygons, k);
      }
    }
    polygons = std::move(kept);
  }
  return cancelled;
}

/** Points that only dropped polygons used. */
void DropUnusedPoints(NaryBooleanResult& result)
{
  std::vector<int64_t> renumber(result.Points.size() / 3, -1);
  std::vector<double> points;
  for (int64_t& id : result.PolygonVertices)
  {
    if (renumber[id] < 0)
    {
      renumber[id] = static_cast<int64_t>(points.size() / 3);
      points.insert(
        points.end(), result.Points.begin() + 3 * id, result.Points.begin() + 3 * id + 3);
    }
    id = renumber[id];
  }
  result.Points.swap(points);
}

void Compute(const std::vector<Mesh>& inputs, const BooleanFunction& f,
  const NaryBooleanOptions& options, std::atomic<int64_t>& processed,
  const std::atomic<bool>& abort, NaryBooleanResult& result)
{
  NaryBooleanStatistics& stats = result.Statistics;
  const auto start = std::chrono::steady_clock::now();
  if (static_cast<int>(inputs.size()) != f.GetNumberOfInputs())
  {
    result.ErrorMessage = "the expression is over " + std::to_string(f.GetNumberOfInputs()) +
      " inputs but " + std::to_string(inputs.size()) + " were given";
    return;
  }

  Topology topology;
  Jitter jitter;
  result.ErrorMessage =
    BuildTopology(inputs, options.Jitter, options.Seed, options.Exact, topology, jitter);
  if (!result.ErrorMessage.empty())
  {
    return;
  }
  if (options.Exact)
  {
    const InputShells shells = ClassifyShells(topology, options.RoundedResults);
    result.ErrorMessage = shells.Error;
    if (!result.ErrorMessage.empty())
    {
      return;
    }
    if (shells.Dropped > 0)
    {
      // Again without the shells that bound nothing; their facets keep their input cells.
      std::vector<std::vector<int64_t>> cells;
      const std::vector<Mesh> kept = KeptInputs(topology, shells, cells);
      topology = Topology();
      result.ErrorMessage = BuildTopology(kept, false, 0, true, topology, jitter);
      if (!result.ErrorMessage.empty())
      {
        return;
      }
      for (int32_t facet = 0; facet < topology.GetNumberOfFacets(); ++facet)
      {
        int64_t& cell = topology.FacetInputCell[facet];
        cell = cells[topology.FacetMesh[facet]][cell];
      }
      stats.DroppedShells = shells.Dropped;
    }
  }
  stats.InputFacets = topology.GetNumberOfFacets();
  stats.TopologySeconds = Seconds(start);

  const auto kdStart = std::chrono::steady_clock::now();
  KdExplorationOptions kd;
  kd.LeafSize = std::max(1, options.LeafSize);
  kd.ParallelThreshold = std::max(2, options.ParallelThreshold);
  std::vector<ExplorationBuffers> buffers = ExploreKd(topology, f, kd, processed, abort);
  std::vector<OutputVertex> vertices;
  LoopletGroups looplets;
  int64_t duplicates = 0;
  MergeBuffers(topology, buffers, vertices, looplets, duplicates);
  stats.Errors += duplicates;
  for (const ExplorationBuffers& b : buffers)
  {
    stats.KdNodes += b.Nodes;
    stats.KdLeaves += b.Leaves;
    stats.KdPrunedCells += b.Pruned;
    stats.KdCopiedCells += b.Copied;
    stats.KdMaxDepth = std::max(stats.KdMaxDepth, b.MaxDepth);
    stats.PredicatesFiltered += b.PredicatesFiltered;
    stats.PredicatesExact += b.PredicatesExact;
  }
  buffers.clear();
  for (const OutputVertex& v : vertices)
  {
    ++stats.VerticesByOrder[v.Order - 1];
  }
  stats.KdVerticesSeconds = Seconds(kdStart);
  if (abort)
  {
    result.ErrorMessage = "aborted";
    return;
  }

  const auto facetStart = std::chrono::steady_clock::now();
  AssembledFacets facets = AssembleFacets(topology, vertices, looplets, options.OutputTriangles);
  stats.Errors += facets.Errors;
  stats.CollapsedFacets = facets.Collapsed;
  stats.PredicatesFiltered += facets.PredicatesFiltered;
  stats.PredicatesExact += facets.PredicatesExact;
  stats.Looplets = facets.Looplets;
  stats.OutputFacets = facets.Loops;

  // Only the vertices that polygons use, in the input frame.
  OutputPolygons output;
  // Numbered in order of first use (cheap, serial), placed back in the input frame in parallel.
  std::vector<int32_t> renumber(vertices.size(), -1), used;
  used.reserve(vertices.size());
  for (int32_t& id : facets.Vertices)
  {
    if (renumber[id] < 0)
    {
      renumber[id] = static_cast<int32_t>(used.size());
      used.push_back(id);
    }
    id = renumber[id];
  }
  output.Points.resize(3 * used.size());
  tbb::parallel_for(
    tbb::blocked_range<size_t>(0, used.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t k = r.begin(); k < r.end(); ++k)
      {
        const OutputVertex& v = vertices[used[k]];
        const double steps[3] = { v.Position.x, v.Position.y, v.Position.z };
        const Vec3 x = topology.Exact ? topology.Grid.ToWorld(steps, 1.0)
                                      : InputFramePosition(topology, jitter, v);
        output.Points[3 * k] = x.x;
        output.Points[3 * k + 1] = x.y;
        output.Points[3 * k + 2] = x.z;
      }
    });
  output.Offsets = std::move(facets.Offsets);
  output.Ids.assign(facets.Vertices.begin(), facets.Vertices.end());
  output.Facet = std::move(facets.Facet);
  output.Flipped = std::move(facets.Flipped);
  const double diagonal = topology.WorldDiagonal();
  const double weldTolerance = 1e-10 * diagonal;
  // Exact mode: points are already one per output position; a weld could only merge distinct
  // ones.
  stats.CollapsedVertices = topology.Exact ? 0 : WeldPolygons(output, weldTolerance);
  // Exact mode: the sheets' overlay splits edges at exact points and so leaves nothing to weld.
  const bool cancelled = topology.Exact
    ? CancelCoincidentSheets(
        topology, output, [&](int64_t id) -> const OutputVertex& { return vertices[used[id]]; })
    : CancelCoincidentSheets(topology, output);
  const int64_t opposite = topology.Exact ? CancelOppositePolygons(output) : 0;
  if (cancelled && !topology.Exact)
  {
    // The overlay's new points may fall on points of polygons outside the shared planes.
    stats.CollapsedVertices += WeldPolygons(output, weldTolerance);
  }
  if (stats.CollapsedVertices > 0 || (cancelled && !topology.Exact))
  {
    RepairCollapses(output, diagonal, weldTolerance);
  }
  result.Points = std::move(output.Points);
  result.PolygonOffsets = std::move(output.Offsets);
  result.PolygonVertices = std::move(output.Ids);
  result.Flipped = std::move(output.Flipped);
  result.InputIndex.reserve(output.Facet.size());
  result.InputCellId.reserve(output.Facet.size());
  for (int32_t facet : output.Facet)
  {
    result.InputIndex.push_back(topology.FacetMesh[facet]);
    result.InputCellId.push_back(topology.FacetInputCell[facet]);
  }
  if (stats.CollapsedVertices > 0 || cancelled || opposite > 0)
  {
    DropUnusedPoints(result);
  }
  // The self-check, in one place for every caller: a result that met inconsistencies or is
  // not closed and consistently oriented is an error, never an output.
  std::string failed = stats.Errors > 0
    ? std::to_string(stats.Errors) + " inconsistencies met (unclosed loops, failed tessellations)"
    : CheckClosedOriented(static_cast<int64_t>(result.Points.size() / 3), result.PolygonOffsets,
        result.PolygonVertices);
  stats.FacetsSeconds = Seconds(facetStart);
  stats.TotalSeconds = Seconds(start);
  if (!failed.empty())
  {
    const NaryBooleanStatistics kept = stats;
    result = NaryBooleanResult();
    result.Statistics = kept;
    result.ErrorMessage =
      "the result failed its own check (" + failed + "): no output rather than a wrong one";
    return;
  }
  result.Ok = true;
}
}

NaryBooleanResult ComputeNaryBoolean(
  const std::vector<Mesh>& inputs, const BooleanFunction& f, const NaryBooleanOptions& options)
{
  NaryBooleanResult result;
  const int threads = WorkerThreads(options.NumberOfThreads);
  result.Statistics.Threads = threads;
  int64_t facets = 0;
  for (const Mesh& m : inputs)
  {
    facets += m.GetNumberOfFacets();
  }
  std::atomic<int64_t> processed{ 0 };
  std::atomic<bool> abort{ false };
  const bool finished = RunWithProgress(
    threads, options.Progress, abort,
    [&] { return facets > 0 ? std::min(0.99, 0.9 * processed.load() / facets) : 0.0; },
    [&] { Compute(inputs, f, options, processed, abort, result); });
  if (!finished)
  {
    result = NaryBooleanResult();
    result.ErrorMessage = "aborted";
  }
  return result;
}
}
