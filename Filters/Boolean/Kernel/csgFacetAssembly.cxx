// SPDX-License-Identifier: BSD-3-Clause
#include "csgFacetAssembly.h"

#include "csgLooplets.h"
#include "csgTessellation.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace csg
{
namespace
{
/** What one block of groups outputs; blocks are fixed ranges of groups, so concatenating
 * them in order gives the same polygons whatever the thread count. */
struct FacetOutput
{
  std::vector<int32_t> Offsets{ 0 };
  std::vector<int32_t> Vertices;
  std::vector<int32_t> Facet;
  std::vector<uint8_t> Flipped;
  int64_t Looplets = 0;
  int64_t Loops = 0;
  int64_t Errors = 0;
};

struct InKey
{
  int32_t Line;
  int8_t Sign;
  double Position; // along the line's canonical direction
  int32_t Looplet;
};

bool StrictlyConvex(const std::vector<Vec3>& points, const std::vector<int32_t>& loop, const Vec3& n)
{
  const size_t count = loop.size();
  for (size_t k = 0; k < count; ++k)
  {
    const Vec3& a = points[loop[k]];
    const Vec3& b = points[loop[(k + 1) % count]];
    const Vec3& c = points[loop[(k + 2) % count]];
    if (!(Dot(Cross(b - a, c - b), n) > 0))
    {
      return false;
    }
  }
  return true;
}

class FacetBuilder
{
public:
  FacetBuilder(const Topology& t, const std::vector<Vec3>& positions, bool triangles)
    : T(t)
    , Positions(positions)
    , Triangles(triangles)
  {
  }

  void Build(const Looplet* looplets, int32_t count, Tessellator& tessellator, FacetOutput& out)
  {
    const int32_t facet = looplets[0].Facet;
    this->CurrentFacet = facet;
    this->CurrentFlipped = looplets[0].Flipped;
    this->Keys.resize(count);
    for (int32_t i = 0; i < count; ++i)
    {
      const Looplet& l = looplets[i];
      this->Keys[i] = { l.InLine, l.InSign,
        Dot(this->Positions[l.Vertex], LineDirection(this->T, facet, l.InLine)), i };
    }
    std::sort(this->Keys.begin(), this->Keys.end(), [](const InKey& a, const InKey& b) {
      return a.Line != b.Line ? a.Line < b.Line
                              : (a.Sign != b.Sign ? a.Sign < b.Sign : a.Position < b.Position);
    });

    // Chain looplets into loops: from each, the FIRST looplet entering along its way out.
    this->Visited.assign(count, 0);
    this->LoopOffsets.assign(1, 0);
    this->LoopPoints.clear();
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
      this->LoopOffsets.push_back(static_cast<int32_t>(this->LoopPoints.size()));
      ++out.Loops;
    }
    if (this->LoopOffsets.size() < 2)
    {
      return;
    }
    this->Emit(facet, looplets[0].Flipped, tessellator, out);
  }

private:
  int32_t First(int32_t facet, const Looplet* looplets, int32_t i) const
  {
    const Looplet& l = looplets[i];
    const double position = Dot(this->Positions[l.Vertex], LineDirection(this->T, facet, l.OutLine));
    auto before = [](const InKey& k, const InKey& probe) {
      return k.Line != probe.Line ? k.Line < probe.Line
                                  : (k.Sign != probe.Sign ? k.Sign < probe.Sign : k.Position < probe.Position);
    };
    const InKey probe{ l.OutLine, l.OutSign, position, -1 };
    if (l.OutSign > 0)
    {
      // The nearest entry strictly further along the line.
      auto it = std::upper_bound(this->Keys.begin(), this->Keys.end(), probe, [&](const InKey& p, const InKey& k) {
        return before(p, k);
      });
      return (it != this->Keys.end() && it->Line == l.OutLine && it->Sign == l.OutSign) ? it->Looplet : -1;
    }
    auto it = std::lower_bound(this->Keys.begin(), this->Keys.end(), probe, before);
    if (it == this->Keys.begin())
    {
      return -1;
    }
    --it;
    return (it->Line == l.OutLine && it->Sign == l.OutSign) ? it->Looplet : -1;
  }

  void Emit(int32_t facet, bool flipped, Tessellator& tessellator, FacetOutput& out)
  {
    // Tessellated in the working frame, where the loops are in general position: points that
    // coincide only in the input frame (an edge through another input's diagonal) may give
    // zero-area triangles there, which the topology pass takes back in as they are.
    const Vec3 normal = flipped ? -this->T.Planes[facet].n : this->T.Planes[facet].n;
    const std::vector<Vec3>& at = this->Positions;
    const size_t loops = this->LoopOffsets.size() - 1;
    if (loops == 1)
    {
      this->Loop.assign(this->LoopPoints.begin(), this->LoopPoints.end());
      if (this->Loop.size() == 3 || (!this->Triangles && StrictlyConvex(at, this->Loop, normal)))
      {
        this->AddPolygon(this->Loop.data(), this->Loop.size(), out);
        return;
      }
      if (StrictlyConvex(at, this->Loop, normal))
      {
        for (size_t k = 1; k + 1 < this->Loop.size(); ++k)
        {
          const int32_t triangle[3] = { this->Loop[0], this->Loop[k], this->Loop[k + 1] };
          this->AddPolygon(triangle, 3, out);
        }
        return;
      }
    }
    this->Tessellated.clear();
    if (!tessellator.Tessellate(this->LoopOffsets, this->LoopPoints, at.data(), normal,
          this->Tessellated))
    {
      ++out.Errors;
      for (size_t l = 0; l < loops; ++l)
      {
        this->AddPolygon(&this->LoopPoints[this->LoopOffsets[l]],
          this->LoopOffsets[l + 1] - this->LoopOffsets[l], out);
      }
      return;
    }
    for (size_t k = 0; k < this->Tessellated.size(); k += 3)
    {
      this->AddPolygon(&this->Tessellated[k], 3, out);
    }
  }

  void AddPolygon(const int32_t* ids, size_t count, FacetOutput& out) const
  {
    out.Vertices.insert(out.Vertices.end(), ids, ids + count);
    out.Offsets.push_back(static_cast<int32_t>(out.Vertices.size()));
    out.Facet.push_back(this->CurrentFacet);
    out.Flipped.push_back(this->CurrentFlipped);
  }

  const Topology& T;
  const std::vector<Vec3>& Positions;
  const bool Triangles;
  int32_t CurrentFacet = -1;
  uint8_t CurrentFlipped = 0;
  std::vector<InKey> Keys;
  std::vector<uint8_t> Visited;
  std::vector<int32_t> LoopOffsets, LoopPoints, Loop, Tessellated;
};
}

AssembledFacets AssembleFacets(const Topology& topology, const std::vector<OutputVertex>& vertices,
  LoopletGroups& groups, bool outputTriangles)
{
  const size_t groupCount = groups.Offsets.size() - 1;
  std::vector<Vec3> positions(vertices.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, vertices.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t v = r.begin(); v < r.end(); ++v)
    {
      positions[v] = vertices[v].Position;
    }
  });
  constexpr size_t blockSize = 64; // groups per block: few allocations, enough blocks to balance
  const size_t blockCount = (groupCount + blockSize - 1) / blockSize;
  std::vector<FacetOutput> outputs(blockCount);
  tbb::enumerable_thread_specific<Tessellator> tessellators;
  // Built by a function: given the arguments themselves, the container would keep copies of
  // them (the whole topology) to construct from.
  tbb::enumerable_thread_specific<FacetBuilder> builders(
    [&] { return FacetBuilder(topology, positions, outputTriangles); });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, blockCount, 1), [&](const tbb::blocked_range<size_t>& r) {
    FacetBuilder& builder = builders.local();
    Tessellator& tessellator = tessellators.local();
    for (size_t block = r.begin(); block < r.end(); ++block)
    {
      FacetOutput& out = outputs[block];
      for (size_t g = block * blockSize; g < std::min(groupCount, (block + 1) * blockSize); ++g)
      {
        Looplet* begin = groups.Looplets.data() + groups.Offsets[g];
        Looplet* end = groups.Looplets.data() + groups.Offsets[g + 1];
        std::sort(begin, end);
        end = std::unique(begin, end, [](const Looplet& a, const Looplet& b) { return a.SameAs(b); });
        out.Looplets += end - begin;
        builder.Build(begin, static_cast<int32_t>(end - begin), tessellator, out);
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
    result.Looplets += o.Looplets;
    result.Loops += o.Loops;
    result.Errors += o.Errors;
    vertexStart[b + 1] = vertexStart[b] + static_cast<int64_t>(o.Vertices.size());
    polygonStart[b + 1] = polygonStart[b] + static_cast<int64_t>(o.Facet.size());
  }
  result.Vertices.resize(vertexStart[blockCount]);
  result.Offsets.resize(polygonStart[blockCount] + 1);
  result.Facet.resize(polygonStart[blockCount]);
  result.Flipped.resize(polygonStart[blockCount]);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, blockCount, 4), [&](const tbb::blocked_range<size_t>& r) {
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
