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
struct FacetOutput
{
  std::vector<int32_t> Offsets{ 0 };
  std::vector<int32_t> Vertices;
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

  static void AddPolygon(const int32_t* ids, size_t count, FacetOutput& out)
  {
    out.Vertices.insert(out.Vertices.end(), ids, ids + count);
    out.Offsets.push_back(static_cast<int32_t>(out.Vertices.size()));
  }

  const Topology& T;
  const std::vector<Vec3>& Positions;
  const bool Triangles;
  std::vector<InKey> Keys;
  std::vector<uint8_t> Visited;
  std::vector<int32_t> LoopOffsets, LoopPoints, Loop, Tessellated;
};
}

AssembledFacets AssembleFacets(const Topology& topology, const std::vector<OutputVertex>& vertices,
  const std::vector<Looplet>& looplets, bool outputTriangles)
{
  // Groups of looplets with the same (facet, orientation): one output facet each.
  std::vector<int64_t> groups;
  for (size_t k = 0; k < looplets.size(); ++k)
  {
    if (k == 0 || looplets[k].Facet != looplets[k - 1].Facet ||
      looplets[k].Flipped != looplets[k - 1].Flipped)
    {
      groups.push_back(static_cast<int64_t>(k));
    }
  }
  groups.push_back(static_cast<int64_t>(looplets.size()));
  const size_t groupCount = groups.size() - 1;

  std::vector<Vec3> positions(vertices.size());
  for (size_t v = 0; v < vertices.size(); ++v)
  {
    positions[v] = vertices[v].Position;
  }
  std::vector<FacetOutput> outputs(groupCount);
  tbb::enumerable_thread_specific<Tessellator> tessellators;
  tbb::enumerable_thread_specific<FacetBuilder> builders(topology, positions, outputTriangles);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, groupCount, 64), [&](const tbb::blocked_range<size_t>& r) {
    FacetBuilder& builder = builders.local();
    Tessellator& tessellator = tessellators.local();
    for (size_t g = r.begin(); g < r.end(); ++g)
    {
      builder.Build(&looplets[groups[g]], static_cast<int32_t>(groups[g + 1] - groups[g]), tessellator,
        outputs[g]);
    }
  });

  // Concatenated in group order, each group's share placed by a prefix sum and copied (and
  // freed) in parallel; the output does not depend on the thread count.
  AssembledFacets result;
  std::vector<int64_t> vertexStart(groupCount + 1, 0), polygonStart(groupCount + 1, 0);
  for (size_t g = 0; g < groupCount; ++g)
  {
    const FacetOutput& o = outputs[g];
    result.Loops += o.Loops;
    result.Errors += o.Errors;
    vertexStart[g + 1] = vertexStart[g] + static_cast<int64_t>(o.Vertices.size());
    polygonStart[g + 1] = polygonStart[g] + static_cast<int64_t>(o.Offsets.size()) - 1;
  }
  result.Vertices.resize(vertexStart[groupCount]);
  result.Offsets.resize(polygonStart[groupCount] + 1);
  result.Facet.resize(polygonStart[groupCount]);
  result.Flipped.resize(polygonStart[groupCount]);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, groupCount, 256), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t g = r.begin(); g < r.end(); ++g)
    {
      FacetOutput& o = outputs[g];
      std::copy(o.Vertices.begin(), o.Vertices.end(), result.Vertices.begin() + vertexStart[g]);
      for (size_t p = 1; p < o.Offsets.size(); ++p)
      {
        const int64_t polygon = polygonStart[g] + static_cast<int64_t>(p) - 1;
        result.Offsets[polygon + 1] = vertexStart[g] + o.Offsets[p];
        result.Facet[polygon] = looplets[groups[g]].Facet;
        result.Flipped[polygon] = looplets[groups[g]].Flipped;
      }
      o = FacetOutput{ {}, {}, 0, 0 }; // freed here, in parallel, not one by one at the end
    }
  });
  return result;
}
}
