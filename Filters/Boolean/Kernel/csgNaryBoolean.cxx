// SPDX-License-Identifier: BSD-3-Clause
#include "csgNaryBoolean.h"

#include "csgCoincidentSheets.h"
#include "csgFacetAssembly.h"
#include "csgInputShells.h"
#include "csgKdExploration.h"
#include "csgProgress.h"
#include "csgResultCheck.h"
#include "csgShellSplit.h"
#include "csgTopologyPass.h"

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

/**
 * A polygon and the reverse of it over the same points bound nothing and are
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
  result.ErrorMessage = BuildTopology(inputs, topology);
  if (!result.ErrorMessage.empty())
  {
    return;
  }
  InputShells shells = ClassifyShells(topology, inputs, options.RoundedResults);
  // Inputs whose shells cross each other: each shell an input of its own, the function over
  // them the positive rule on their windings' sum.
  ShellSplit split;
  const BooleanFunction* function = &f;
  if (shells.Error.empty() &&
    std::find(shells.CrossingShells.begin(), shells.CrossingShells.end(), 1) !=
      shells.CrossingShells.end())
  {
    split = SplitCrossingShells(topology, shells, f, options.RoundedResults);
    if (split.Inputs.empty())
    {
      result.ErrorMessage = "an input whose shells cross bounds nothing (shells of no volume)";
      return;
    }
    topology = Topology();
    result.ErrorMessage = BuildTopology(split.Inputs, topology);
    if (!result.ErrorMessage.empty())
    {
      return;
    }
    for (int32_t facet = 0; facet < topology.GetNumberOfFacets(); ++facet)
    {
      int64_t& cell = topology.FacetInputCell[facet];
      cell = split.Cells[topology.FacetMesh[facet]][cell];
    }
    shells = ClassifyShells(topology, split.Inputs, split.Rounded);
    function = split.Function.get();
    stats.SplitShells = static_cast<int64_t>(split.Inputs.size() - inputs.size());
  }
  result.ErrorMessage = shells.Error;
  if (!result.ErrorMessage.empty())
  {
    return;
  }
  stats.SnapCrossings = shells.SnapCrossings;
  if (shells.Dropped > 0)
  {
    // Again without the shells that bound nothing; their facets keep their input cells.
    std::vector<std::vector<int64_t>> cells;
    const std::vector<Mesh> kept = KeptInputs(topology, shells, cells);
    topology = Topology();
    result.ErrorMessage = BuildTopology(kept, topology);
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
  stats.InputFacets = topology.GetNumberOfFacets();
  stats.TopologySeconds = Seconds(start);

  const auto kdStart = std::chrono::steady_clock::now();
  KdExplorationOptions kd;
  kd.LeafSize = std::max(1, options.LeafSize);
  kd.ParallelThreshold = std::max(2, options.ParallelThreshold);
  std::vector<ExplorationBuffers> buffers = ExploreKd(topology, *function, kd, processed, abort);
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
  stats.InvertedFacets = facets.Inverted;
  stats.PredicatesFiltered += facets.PredicatesFiltered;
  stats.PredicatesExact += facets.PredicatesExact;
  stats.Looplets = facets.Looplets;
  stats.OutputFacets = facets.Loops;

  // Only the vertices that polygons use, in the input frame.
  OutputPolygons output;
  // Numbered in order of first use (cheap, serial), rounded to world coordinates in parallel.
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
        const Vec3 x = topology.Grid.ToWorld(steps, 1.0);
        output.Points[3 * k] = x.x;
        output.Points[3 * k + 1] = x.y;
        output.Points[3 * k + 2] = x.z;
      }
    });
  output.Offsets = std::move(facets.Offsets);
  output.Ids.assign(facets.Vertices.begin(), facets.Vertices.end());
  output.Facet = std::move(facets.Facet);
  output.Flipped = std::move(facets.Flipped);
  // Points are one per output position; the sheets' overlay splits edges at exact points.
  FacetCounts sheetCounts;
  const bool cancelled = CancelCoincidentSheets(
    topology, output, [&](int64_t id) -> const OutputVertex& { return vertices[used[id]]; },
    options.OutputTriangles, sheetCounts);
  stats.CollapsedFacets += sheetCounts.Collapsed;
  stats.InvertedFacets += sheetCounts.Inverted;
  const int64_t opposite = CancelOppositePolygons(output);
  result.Points = std::move(output.Points);
  result.PolygonOffsets = std::move(output.Offsets);
  result.PolygonVertices = std::move(output.Ids);
  result.Flipped = std::move(output.Flipped);
  result.InputIndex.reserve(output.Facet.size());
  result.InputCellId.reserve(output.Facet.size());
  for (size_t k = 0; k < output.Facet.size(); ++k)
  {
    const int m = topology.FacetMesh[output.Facet[k]];
    result.InputIndex.push_back(split.Original.empty() ? m : split.Original[m]);
    result.InputCellId.push_back(topology.FacetInputCell[output.Facet[k]]);
    if (!split.Flipped.empty())
    {
      result.Flipped[k] ^= split.Flipped[m]; // as the original facet was oriented
    }
  }
  if (cancelled || opposite > 0)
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
