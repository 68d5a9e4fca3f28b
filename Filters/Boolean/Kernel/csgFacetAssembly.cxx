// SPDX-License-Identifier: BSD-3-Clause
#include "csgFacetAssembly.h"

#include "csgExactPredicates.h"
#include "csgLoopTessellation.h"
#include "csgLooplets.h"
#include "csgVertexClassification.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <tuple>

namespace csg
{
namespace
{
struct InKey
{
  int32_t Line;
  int8_t Sign;
  int32_t Looplet;
  int32_t Vertex;
};

/**
 * Is vertex x before vertex y along the line that facet f shares with `line`, in its
 * canonical sense (Looplet)? Both lie on it. Along an input edge (ascending point ids) y is an
 * end point or the edge's crossing with a plane h, and x is before it if it is on the first
 * end point's side of h. Along a crossing d = n_f x n_g, y = f, g and a third plane h meet:
 * y - x = lambda d with h(x) = -lambda (n_h . d), so x is before y when h(x) (n_h . d) < 0.
 */
bool Before(const Topology& t, const std::vector<OutputVertex>& vertices, int32_t f, int32_t line,
  int32_t xi, int32_t yi)
{
  if (xi == yi)
  {
    return false;
  }
  const OutputVertex &vx = vertices[xi], &vy = vertices[yi];
  if (t.FacetMesh[f] == t.FacetMesh[line])
  {
    const int32_t slot = t.EdgeSlot(f, line);
    const int32_t first = std::min(t.FacetPoints[slot], t.SlotEnd(f, slot));
    if (vx.Order == 1 || vy.Order == 1)
    {
      return vx.Order == 1 ? vx.A == first : vy.A != first;
    }
    const IntPlane& h = t.IntPlanes[vy.C];
    const int mesh = t.FacetMesh[f];
    return PerturbedSide(h, ExactVertex(t, vx)) == PerturbedSide(h, t.GridPoints[first], mesh);
  }
  // A third plane through y: of order 3, its third facet; of order 2, the other facet of its
  // edge, or where that one is coplanar (the flat diagonal of a quad) a plane through the edge
  // along an axis, either way one that cuts the line.
  const IntPlane &pf = t.IntPlanes[f], &pl = t.IntPlanes[line];
  IntPlane h;
  if (vy.Order == 3)
  {
    h = t.IntPlanes[vy.A != f && vy.A != line ? vy.A : (vy.B != f && vy.B != line ? vy.B : vy.C)];
  }
  else
  {
    const int32_t e1 = vy.A, e2 = t.FacetNeighbors[vy.B];
    const int32_t other = vy.C == line ? f : line; // the facet whose edge crosses
    h = t.IntPlanes[e1 == other ? e2 : e1];
    const int32_t a = t.FacetPoints[vy.B], b = t.SlotEnd(vy.A, vy.B);
    for (int axis = 0; axis < 3 && TripleSign(h, pf, pl) == 0; ++axis)
    {
      h = AxisEdgePlane(t.GridPoints[a], t.GridPoints[b], axis, t.FacetMesh[vy.A]);
    }
  }
  return PerturbedSide(h, ExactVertex(t, vx)) * TripleSign(h, pf, pl) < 0;
}

class FacetBuilder
{
public:
  FacetBuilder(const Topology& t, const std::vector<OutputVertex>& vertices,
    const std::vector<Vec3>& positions, const std::vector<int32_t>& same, bool triangles)
    : T(t)
    , Vertices(vertices)
    , Same(same)
    , Tessellator(t, vertices, positions, same, triangles)
  {
  }

  void Build(const Looplet* looplets, int32_t count, FacetOutput& out)
  {
    const int32_t facet = looplets[0].Facet;
    this->Keys.resize(count);
    for (int32_t i = 0; i < count; ++i)
    {
      const Looplet& l = looplets[i];
      this->Keys[i] = { l.InLine, l.InSign, i, l.Vertex };
    }
    std::sort(this->Keys.begin(), this->Keys.end(),
      [&](const InKey& a, const InKey& b) { return this->KeyBefore(facet, a, b); });

    // Chain looplets into loops: from each, the FIRST looplet entering along its way out.
    this->Visited.assign(count, 0);
    this->LoopOffsets.assign(1, 0);
    this->LoopPoints.clear();
    this->UnmergedOffsets.assign(1, 0);
    this->UnmergedPoints.clear();
    for (int32_t start = 0; start < count; ++start)
    {
      if (this->Visited[start])
      {
        continue;
      }
      const size_t loopBegin = this->LoopPoints.size();
      int32_t current = start;
      bool closed = false;
      for (int32_t steps = 0; steps <= count; ++steps)
      {
        this->Visited[current] = 1;
        this->LoopPoints.push_back(looplets[current].Vertex);
        const int32_t next = this->First(facet, looplets, current);
        if (next == start)
        {
          closed = true;
          break;
        }
        if (next < 0 || this->Visited[next])
        {
          break;
        }
        current = next;
      }
      if (!closed || this->LoopPoints.size() - loopBegin < 3)
      {
        ++out.Errors;
        this->LoopPoints.resize(loopBegin);
        continue;
      }
      this->UnmergedPoints.insert(
        this->UnmergedPoints.end(), this->LoopPoints.begin() + loopBegin, this->LoopPoints.end());
      this->UnmergedOffsets.push_back(static_cast<int32_t>(this->UnmergedPoints.size()));
      if (this->Merge(loopBegin) < 3)
      {
        // One point per output position, the same in every facet so that edges
        // still pair up; a loop left with fewer than 3 (a sliver the perturbation opened, of
        // no area at ε = 0) gives no polygon.
        ++out.Collapsed;
        this->LoopPoints.resize(loopBegin);
        continue;
      }
      this->LoopOffsets.push_back(static_cast<int32_t>(this->LoopPoints.size()));
      ++out.Loops;
    }
    if (this->LoopOffsets.size() < 2)
    {
      return;
    }
    this->Tessellator.Emit(facet, looplets[0].Flipped != 0, this->LoopOffsets, this->LoopPoints,
      this->UnmergedOffsets, this->UnmergedPoints, out);
  }

private:
  int32_t First(int32_t facet, const Looplet* looplets, int32_t i) const
  {
    const Looplet& l = looplets[i];
    auto before = [&](const InKey& k, const InKey& probe) {
      return this->KeyBefore(facet, k, probe);
    };
    const InKey probe{ l.OutLine, l.OutSign, -1, l.Vertex };
    if (l.OutSign > 0)
    {
      // The nearest entry strictly further along the line.
      auto it = std::upper_bound(this->Keys.begin(), this->Keys.end(), probe,
        [&](const InKey& p, const InKey& k) { return before(p, k); });
      return (it != this->Keys.end() && it->Line == l.OutLine && it->Sign == l.OutSign)
        ? it->Looplet
        : -1;
    }
    auto it = std::lower_bound(this->Keys.begin(), this->Keys.end(), probe, before);
    if (it == this->Keys.begin())
    {
      return -1;
    }
    --it;
    return (it->Line == l.OutLine && it->Sign == l.OutSign) ? it->Looplet : -1;
  }

  /** The loop from `begin` with each vertex replaced by the first at its output position,
   * repeats in a row dropped and spikes (a -> b -> a, which walk one edge both ways) cut off;
   * its new length. */
  size_t Merge(size_t begin)
  {
    // A stack: each point either repeats the last one, closes a spike with the one before it,
    // or goes on the loop.
    size_t kept = begin;
    auto push = [&](int32_t id) {
      if (kept > begin && this->LoopPoints[kept - 1] == id)
      {
        return;
      }
      if (kept - begin >= 2 && this->LoopPoints[kept - 2] == id)
      {
        --kept;
        return;
      }
      this->LoopPoints[kept++] = id;
    };
    for (size_t k = begin; k < this->LoopPoints.size(); ++k)
    {
      push(this->Same[this->LoopPoints[k]]);
    }
    // Around the join of the loop's end and start.
    for (bool changed = true; changed && kept - begin >= 2;)
    {
      changed = false;
      if (this->LoopPoints[kept - 1] == this->LoopPoints[begin])
      {
        --kept;
        changed = true;
      }
      else if (kept - begin >= 3 && this->LoopPoints[kept - 2] == this->LoopPoints[begin])
      {
        kept -= 2; // ... a, b | a ...: the spike to b
        changed = true;
      }
      else if (kept - begin >= 3 && this->LoopPoints[kept - 1] == this->LoopPoints[begin + 1])
      {
        // ... b | a, b ...: the spike to a, at the start
        std::rotate(this->LoopPoints.begin() + begin, this->LoopPoints.begin() + begin + 1,
          this->LoopPoints.begin() + kept);
        kept -= 2;
        changed = true;
      }
    }
    this->LoopPoints.resize(kept);
    return kept - begin;
  }

  /** Keys by line, sign, then place along the line, by the vertices' definitions. */
  bool KeyBefore(int32_t facet, const InKey& a, const InKey& b) const
  {
    if (a.Line != b.Line || a.Sign != b.Sign)
    {
      return a.Line != b.Line ? a.Line < b.Line : a.Sign < b.Sign;
    }
    return Before(this->T, this->Vertices, facet, a.Line, a.Vertex, b.Vertex);
  }

  const Topology& T;
  const std::vector<OutputVertex>& Vertices;
  const std::vector<int32_t>& Same; // the first vertex at each output position
  LoopTessellator Tessellator;
  std::vector<InKey> Keys;
  std::vector<uint8_t> Visited;
  std::vector<int32_t> LoopOffsets, LoopPoints;
  std::vector<int32_t> UnmergedOffsets, UnmergedPoints; // the loops before Merge
};
}

AssembledFacets AssembleFacets(const Topology& topology, const std::vector<OutputVertex>& vertices,
  LoopletGroups& groups, bool outputTriangles)
{
  const size_t groupCount = groups.Offsets.size() - 1;
  std::vector<Vec3> positions(vertices.size());
  tbb::parallel_for(
    tbb::blocked_range<size_t>(0, vertices.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t v = r.begin(); v < r.end(); ++v)
      {
        positions[v] = vertices[v].Position;
      }
    });
  // Vertices at one output position are one output point (positions are rounded exactly, so
  // the same point always gets the same one).
  std::vector<int32_t> order(vertices.size()), same(vertices.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int32_t v) {
    return std::make_tuple(positions[v].x, positions[v].y, positions[v].z, v);
  };
  tbb::parallel_sort(
    order.begin(), order.end(), [&](int32_t a, int32_t b) { return key(a) < key(b); });
  for (size_t k = 0; k < order.size(); ++k)
  {
    const bool repeat = k > 0 && std::get<0>(key(order[k])) == std::get<0>(key(order[k - 1])) &&
      std::get<1>(key(order[k])) == std::get<1>(key(order[k - 1])) &&
      std::get<2>(key(order[k])) == std::get<2>(key(order[k - 1]));
    same[order[k]] = repeat ? same[order[k - 1]] : order[k];
  }
  constexpr size_t blockSize = 64; // groups per block: few allocations, enough blocks to balance
  const size_t blockCount = (groupCount + blockSize - 1) / blockSize;
  std::vector<FacetOutput> outputs(blockCount);
  // Built by a function: given the arguments themselves, the container would keep copies of
  // them (the whole topology) to construct from.
  tbb::enumerable_thread_specific<FacetBuilder> builders(
    [&] { return FacetBuilder(topology, vertices, positions, same, outputTriangles); });
  tbb::parallel_for(
    tbb::blocked_range<size_t>(0, blockCount, 1), [&](const tbb::blocked_range<size_t>& r) {
      FacetBuilder& builder = builders.local();
      for (size_t block = r.begin(); block < r.end(); ++block)
      {
        FacetOutput& out = outputs[block];
        for (size_t g = block * blockSize; g < std::min(groupCount, (block + 1) * blockSize); ++g)
        {
          Looplet* begin = groups.Looplets.data() + groups.Offsets[g];
          Looplet* end = groups.Looplets.data() + groups.Offsets[g + 1];
          std::sort(begin, end);
          end =
            std::unique(begin, end, [](const Looplet& a, const Looplet& b) { return a.SameAs(b); });
          out.Looplets += end - begin;
          CountPredicates(out.PredicatesFiltered, out.PredicatesExact,
            [&] { builder.Build(begin, static_cast<int32_t>(end - begin), out); });
        }
      }
    });

  // Concatenated in block order, each block's share placed by a prefix sum and copied (and
  // freed) in parallel.
  AssembledFacets result;
  std::vector<int64_t> vertexStart(blockCount + 1, 0), polygonStart(blockCount + 1, 0);
  for (size_t b = 0; b < blockCount; ++b)
  {
    const FacetOutput& o = outputs[b];
    result.Add(o);
    vertexStart[b + 1] = vertexStart[b] + static_cast<int64_t>(o.Vertices.size());
    polygonStart[b + 1] = polygonStart[b] + static_cast<int64_t>(o.Facet.size());
  }
  result.Vertices.resize(vertexStart[blockCount]);
  result.Offsets.resize(polygonStart[blockCount] + 1);
  result.Facet.resize(polygonStart[blockCount]);
  result.Flipped.resize(polygonStart[blockCount]);
  tbb::parallel_for(
    tbb::blocked_range<size_t>(0, blockCount, 4), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t b = r.begin(); b < r.end(); ++b)
      {
        FacetOutput& o = outputs[b];
        std::copy(o.Vertices.begin(), o.Vertices.end(), result.Vertices.begin() + vertexStart[b]);
        std::copy(o.Facet.begin(), o.Facet.end(), result.Facet.begin() + polygonStart[b]);
        std::copy(o.Flipped.begin(), o.Flipped.end(), result.Flipped.begin() + polygonStart[b]);
        for (size_t p = 1; p < o.Offsets.size(); ++p)
        {
          result.Offsets[polygonStart[b] + static_cast<int64_t>(p)] = vertexStart[b] + o.Offsets[p];
        }
        o = FacetOutput{}; // freed here, in parallel, not one by one at the end
      }
    });
  return result;
}
}
