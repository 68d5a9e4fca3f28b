// SPDX-License-Identifier: BSD-3-Clause
#include "csgFacetAssembly.h"

#include "csgCoplanarPredicates.h"
#include "csgExactPredicates.h"
#include "csgExactTriangulation.h"
#include "csgLooplets.h"
#include "csgVertexClassification.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <tuple>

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
  int64_t Collapsed = 0;
  int64_t Inverted = 0;
  int64_t PredicatesFiltered = 0, PredicatesExact = 0;

  /** Where the polygons end, to take back those added after it. */
  struct Mark
  {
    size_t Polygons;
    int64_t Collapsed, Inverted;
  };
  Mark Save() const { return { this->Facet.size(), this->Collapsed, this->Inverted }; }
  void Restore(const Mark& m)
  {
    this->Offsets.resize(m.Polygons + 1);
    this->Vertices.resize(this->Offsets.back());
    this->Facet.resize(m.Polygons);
    this->Flipped.resize(m.Polygons);
    this->Collapsed = m.Collapsed;
    this->Inverted = m.Inverted;
  }
};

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

bool StrictlyConvex(
  const std::vector<Vec3>& points, const std::vector<int32_t>& loop, const Vec3& n)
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

/** Directed edges (a, b), each cancelled by one (b, a), sorted: what a surface's boundary
 * walks. */
std::vector<std::pair<int32_t, int32_t>> Boundary(std::vector<std::pair<int32_t, int32_t>> edges)
{
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int32_t, int32_t>> left;
  for (const auto& e : edges)
  {
    const std::pair<int32_t, int32_t> reverse{ e.second, e.first };
    const auto it = std::equal_range(edges.begin(), edges.end(), reverse);
    const auto same = std::equal_range(edges.begin(), edges.end(), e);
    // Of k uses and r reverses, |k - r| remain in the direction used more.
    if (same.second - same.first > it.second - it.first && e.first != e.second)
    {
      left.push_back(e);
    }
  }
  left.erase(std::unique(left.begin(), left.end()), left.end());
  return left;
}

/** Whether the triangles have the loops' boundary: a tessellation that lost part of it (a
 * fin of no area) does not. */
bool SameBoundary(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
  const std::vector<int32_t>& triangles)
{
  std::vector<std::pair<int32_t, int32_t>> loops, tiles;
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    for (int32_t k = loopOffsets[l]; k < loopOffsets[l + 1]; ++k)
    {
      loops.emplace_back(
        loopPoints[k], loopPoints[k + 1 < loopOffsets[l + 1] ? k + 1 : loopOffsets[l]]);
    }
  }
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      tiles.emplace_back(triangles[t + k], triangles[t + (k + 1) % 3]);
    }
  }
  return Boundary(loops) == Boundary(tiles);
}

class FacetBuilder
{
public:
  FacetBuilder(const Topology& t, const std::vector<OutputVertex>& vertices,
    const std::vector<Vec3>& positions, const std::vector<int32_t>& same, bool triangles)
    : T(t)
    , Vertices(vertices)
    , Positions(positions)
    , Same(same)
    , Triangles(triangles)
  {
  }

  void Build(const Looplet* looplets, int32_t count, FacetOutput& out)
  {
    const int32_t facet = looplets[0].Facet;
    this->CurrentFacet = facet;
    this->CurrentFlipped = looplets[0].Flipped;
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
    this->Emit(facet, looplets[0].Flipped, out);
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

  /** A single loop that is a triangle or strictly convex, output directly; false otherwise. */
  bool EmitConvex(const Vec3& normal, FacetOutput& out)
  {
    if (this->LoopOffsets.size() != 2)
    {
      return false;
    }
    const std::vector<Vec3>& at = this->Positions;
    this->Loop.assign(this->LoopPoints.begin(), this->LoopPoints.end());
    if (this->Loop.size() == 3 || (!this->Triangles && StrictlyConvex(at, this->Loop, normal)))
    {
      this->AddPolygon(this->Loop.data(), this->Loop.size(), out);
      return true;
    }
    if (!StrictlyConvex(at, this->Loop, normal))
    {
      return false;
    }
    for (size_t k = 1; k + 1 < this->Loop.size(); ++k)
    {
      const int32_t triangle[3] = { this->Loop[0], this->Loop[k], this->Loop[k + 1] };
      this->AddPolygon(triangle, 3, out);
    }
    return true;
  }

  /** Whether a, b, c are on one line, and the sign of (b - a) . (c - b), exactly on their
   * output positions (lattice points). */
  int Straight(int32_t a, int32_t b, int32_t c, bool& collinear) const
  {
    const LatticePoint pa = ToLattice(this->Positions[a]), pb = ToLattice(this->Positions[b]),
                       pc = ToLattice(this->Positions[c]);
    Int128 u[3], v[3];
    for (int i = 0; i < 3; ++i)
    {
      u[i] = static_cast<Int128>(pb[i]) - pa[i];
      v[i] = static_cast<Int128>(pc[i]) - pb[i];
    }
    collinear =
      u[1] * v[2] == u[2] * v[1] && u[2] * v[0] == u[0] * v[2] && u[0] * v[1] == u[1] * v[0];
    return Sign(u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
  }

  /** Whether a, b, c are exactly on one line before rounding: not where their output positions
   * turn in some projection by more than rounding can; else the vertices' definitions decide. */
  bool CollinearBeforeRounding(int32_t a, int32_t b, int32_t c) const
  {
    const LatticePoint pa = ToLattice(this->Positions[a]), pb = ToLattice(this->Positions[b]),
                       pc = ToLattice(this->Positions[c]);
    for (int axis = 0; axis < 3; ++axis)
    {
      if (RoundedOrientation(pa, pb, pc, axis) != 0)
      {
        return false;
      }
    }
    return Collinear(ExactVertex(this->T, this->Vertices[a]),
      ExactVertex(this->T, this->Vertices[b]), ExactVertex(this->T, this->Vertices[c]));
  }

  /**
   * Cuts the fins off the loops (a corner B whose neighbours A and C are on its line
   * and on one side of it: the rounding flattened a sliver there). Each goes out as the
   * triangle A, B, C without area, which walks A -> B -> C as the loop did and C -> A against
   * the loop left: the boundary is kept, the fin counted.
   */
  void CutFins(FacetOutput& out)
  {
    // A tip on one line with its neighbours after rounding, or already before it (a sliver
    // the perturbation opened along another facet's plane).
    auto fin = [&](int32_t a, int32_t b, int32_t c) {
      bool collinear;
      return this->Straight(a, b, c, collinear) < 0 &&
        (collinear || this->CollinearBeforeRounding(a, b, c));
    };
    std::vector<int32_t> offsets{ 0 }, points;
    for (size_t l = 0; l + 1 < this->LoopOffsets.size(); ++l)
    {
      std::vector<int32_t> loop(this->LoopPoints.begin() + this->LoopOffsets[l],
        this->LoopPoints.begin() + this->LoopOffsets[l + 1]);
      for (size_t k = 0; loop.size() >= 3 && k < loop.size();)
      {
        const size_t n = loop.size();
        const int32_t a = loop[(k + n - 1) % n], b = loop[k], c = loop[(k + 1) % n];
        if (a == c)
        {
          // A spike walks one edge both ways: it goes, leaving one a.
          const size_t next = (k + 1) % n;
          loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(std::max(k, next)));
          loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(std::min(k, next)));
          k = 0;
          continue;
        }
        if (!fin(a, b, c))
        {
          ++k;
          continue;
        }
        const int32_t triangle[3] = { a, b, c };
        this->AddPolygon(triangle, 3, out);
        ++out.Collapsed;
        loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(k));
        k = k == 0 ? 0 : k - 1; // the corner before may be a fin's tip now
      }
      if (loop.size() >= 3)
      {
        points.insert(points.end(), loop.begin(), loop.end());
        offsets.push_back(static_cast<int32_t>(points.size()));
      }
    }
    this->LoopOffsets.swap(offsets);
    this->LoopPoints.swap(points);
  }

  /**
   * Where the rounding made loops touch, a corner v strictly inside an edge x -> y
   * of a loop of the facet: the edge goes through v, with the triangle x, y, v (no area: it
   * walks x -> y and takes back the two halves), and loops through a corner twice are split
   * there, so that each tessellates on its own. Whether anything changed.
   */
  bool ResolveTouches(FacetOutput& out)
  {
    std::vector<std::vector<int32_t>> loops;
    for (size_t l = 0; l + 1 < this->LoopOffsets.size(); ++l)
    {
      loops.emplace_back(this->LoopPoints.begin() + this->LoopOffsets[l],
        this->LoopPoints.begin() + this->LoopOffsets[l + 1]);
    }
    auto inside = [&](int32_t v, int32_t x, int32_t y) {
      bool collinear;
      // x -> v -> y goes straight on: v between them on their line, after rounding or
      // already before it.
      return v != x && v != y && this->Straight(x, v, y, collinear) > 0 &&
        (collinear || this->CollinearBeforeRounding(x, v, y));
    };
    bool changed = false;
    for (bool again = true; again;)
    {
      again = false;
      for (auto& loop : loops)
      {
        for (size_t k = 0; k < loop.size() && !again; ++k)
        {
          const int32_t x = loop[k], y = loop[(k + 1) % loop.size()];
          for (const auto& other : loops)
          {
            const auto v =
              std::find_if(other.begin(), other.end(), [&](int32_t c) { return inside(c, x, y); });
            if (v != other.end())
            {
              const int32_t corner = *v, triangle[3] = { x, y, corner };
              this->AddPolygon(triangle, 3, out);
              ++out.Collapsed;
              loop.insert(loop.begin() + static_cast<std::ptrdiff_t>(k + 1), corner);
              again = changed = true;
              break;
            }
          }
        }
      }
    }
    // Split at repeated corners: [.. v, piece .., v ..] leaves the piece as a loop of its own.
    for (size_t l = 0; l < loops.size(); ++l)
    {
      for (size_t i = 0; i < loops[l].size();)
      {
        const auto j = std::find(
          loops[l].begin() + static_cast<std::ptrdiff_t>(i) + 1, loops[l].end(), loops[l][i]);
        if (j == loops[l].end())
        {
          ++i;
          continue;
        }
        std::vector<int32_t> piece(loops[l].begin() + static_cast<std::ptrdiff_t>(i), j);
        loops[l].erase(loops[l].begin() + static_cast<std::ptrdiff_t>(i), j);
        loops.push_back(std::move(piece));
        changed = true;
        i = 0;
      }
    }
    this->LoopOffsets.assign(1, 0);
    this->LoopPoints.clear();
    for (const auto& loop : loops)
    {
      if (loop.size() >= 3)
      {
        this->LoopPoints.insert(this->LoopPoints.end(), loop.begin(), loop.end());
        this->LoopOffsets.push_back(static_cast<int32_t>(this->LoopPoints.size()));
      }
    }
    return changed;
  }

  void AddLoops(FacetOutput& out)
  {
    for (size_t l = 0; l + 1 < this->LoopOffsets.size(); ++l)
    {
      this->AddPolygon(&this->LoopPoints[this->LoopOffsets[l]],
        this->LoopOffsets[l + 1] - this->LoopOffsets[l], out);
    }
  }

  void Emit(int32_t facet, bool flipped, FacetOutput& out)
  {
    // Tessellated in the working frame, where the loops are in general position: points that
    // coincide only in the input frame (an edge through another input's diagonal) may give
    // zero-area triangles there, which the topology pass takes back in as they are.
    const Vec3 normal = flipped ? -this->T.Planes[facet].n : this->T.Planes[facet].n;
    const FacetOutput::Mark start = out.Save();
    this->CutFins(out);
    if (this->LoopOffsets.size() < 2)
    {
      return;
    }
    if (this->EmitConvex(normal, out))
    {
      return;
    }
    auto tessellate = [&] {
      // On the lattice positions, else (rounding made loops cross, touch or turn) on the
      // vertices' exact points.
      this->Tessellated.clear();
      if (TriangulateWinding(this->LoopOffsets, this->LoopPoints, this->Positions.data(), normal,
            false, false, this->Tessellated))
      {
        return true;
      }
      this->Tessellated.clear();
      return TriangulateWindingExactly(
        this->LoopOffsets, this->LoopPoints,
        [&](int32_t id) { return ExactVertex(this->T, this->Vertices[id]); }, normal, false, false,
        this->Tessellated);
    };
    bool tessellated = tessellate();
    if (tessellated && !SameBoundary(this->LoopOffsets, this->LoopPoints, this->Tessellated) &&
      this->ResolveTouches(out))
    {
      if (this->LoopOffsets.size() < 2 || this->EmitConvex(normal, out))
      {
        return;
      }
      tessellated = tessellate();
    }
    if (!tessellated || !SameBoundary(this->LoopOffsets, this->LoopPoints, this->Tessellated))
    {
      // Rounding made the loops overlap, or left loops of no area in part that no fin or touch
      // above explains: what the fins and touches gave goes, for the loops before merging.
      out.Restore(start);
      if (this->TessellateUnmerged(normal, out))
      {
        return;
      }
      // As polygons the loops would not be simple, which consumers triangulate wrong: an
      // inconsistency, so that the result fails its check.
      ++out.Errors;
      this->AddLoops(out);
      return;
    }
    for (size_t k = 0; k < this->Tessellated.size(); k += 3)
    {
      this->AddPolygon(&this->Tessellated[k], 3, out);
    }
  }

  /**
   * Where rounding made the merged loops overlap (two crossings of one facet with sheets a
   * rounding unit apart, merged at their ends but not between them): the loops as the
   * exploration found them, which do not overlap, triangulated on their exact points, each
   * corner then the first vertex at its output position. Triangles that leaves with a repeated
   * corner go (their other two edges cancel); those rounding turned over stay, counted, so that
   * the surface stays closed. What the tiles then leave of the loops' boundary (pieces rounding
   * collapsed, an edge walked in pieces through a point on it where loops touch at ε = 0) is
   * closed by polygons of no area, so that each facet walks what its neighbours walk.
   */
  bool TessellateUnmerged(const Vec3& normal, FacetOutput& out)
  {
    this->Tessellated.clear();
    if (!TriangulateWindingExactly(
          this->UnmergedOffsets, this->UnmergedPoints,
          [&](int32_t id) { return ExactVertex(this->T, this->Vertices[id]); }, normal, false,
          false, this->Tessellated))
    {
      return false;
    }
    using Edge = std::pair<int32_t, int32_t>;
    std::vector<Edge> loopEdges, tileEdges;
    for (size_t l = 0; l + 1 < this->UnmergedOffsets.size(); ++l)
    {
      const int32_t begin = this->UnmergedOffsets[l], end = this->UnmergedOffsets[l + 1];
      for (int32_t k = begin; k < end; ++k)
      {
        loopEdges.emplace_back(this->Same[this->UnmergedPoints[k]],
          this->Same[this->UnmergedPoints[k + 1 < end ? k + 1 : begin]]);
      }
    }
    const FacetOutput::Mark before = out.Save();
    for (size_t k = 0; k < this->Tessellated.size(); k += 3)
    {
      const int32_t triangle[3] = { this->Same[this->Tessellated[k]],
        this->Same[this->Tessellated[k + 1]], this->Same[this->Tessellated[k + 2]] };
      if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[2] == triangle[0])
      {
        continue;
      }
      const Vec3 &a = this->Positions[triangle[0]], &b = this->Positions[triangle[1]],
                 &c = this->Positions[triangle[2]];
      out.Inverted += !(Dot(Cross(b - a, c - b), normal) > 0);
      this->AddPolygon(triangle, 3, out);
      for (int i = 0; i < 3; ++i)
      {
        tileEdges.emplace_back(triangle[i], triangle[(i + 1) % 3]);
      }
    }
    // What the tiles' boundary lacks of the loops' (pieces of no area once rounded, and edges
    // walked in pieces through a point on them): cycles, each closed by a polygon.
    const std::vector<Edge> loops = Boundary(loopEdges), tiles = Boundary(tileEdges);
    std::vector<Edge> gaps;
    std::set_difference(
      loops.begin(), loops.end(), tiles.begin(), tiles.end(), std::back_inserter(gaps));
    std::vector<Edge> extra;
    std::set_difference(
      tiles.begin(), tiles.end(), loops.begin(), loops.end(), std::back_inserter(extra));
    for (const Edge& e : extra)
    {
      gaps.emplace_back(e.second, e.first);
    }
    std::sort(gaps.begin(), gaps.end());
    std::vector<uint8_t> used(gaps.size(), 0);
    for (size_t start = 0; start < gaps.size(); ++start)
    {
      if (used[start])
      {
        continue;
      }
      used[start] = 1;
      this->Loop.assign({ gaps[start].first, gaps[start].second });
      while (this->Loop.back() != this->Loop.front())
      {
        auto next =
          std::lower_bound(gaps.begin(), gaps.end(), Edge{ this->Loop.back(), INT32_MIN });
        while (next != gaps.end() && next->first == this->Loop.back() && used[next - gaps.begin()])
        {
          ++next;
        }
        if (next == gaps.end() || next->first != this->Loop.back())
        {
          out.Restore(before); // the boundaries differ by more than cycles
          return false;
        }
        used[next - gaps.begin()] = 1;
        this->Loop.push_back(next->second);
      }
      for (size_t k = 1; k + 2 < this->Loop.size(); ++k)
      {
        const int32_t piece[3] = { this->Loop[0], this->Loop[k], this->Loop[k + 1] };
        this->AddPolygon(piece, 3, out);
        ++out.Collapsed;
      }
    }
    return true;
  }

  void AddPolygon(const int32_t* ids, size_t count, FacetOutput& out) const
  {
    out.Vertices.insert(out.Vertices.end(), ids, ids + count);
    out.Offsets.push_back(static_cast<int32_t>(out.Vertices.size()));
    out.Facet.push_back(this->CurrentFacet);
    out.Flipped.push_back(this->CurrentFlipped);
  }

  const Topology& T;
  const std::vector<OutputVertex>& Vertices;
  const std::vector<Vec3>& Positions;
  const std::vector<int32_t>& Same; // the first vertex at each output position
  const bool Triangles;
  int32_t CurrentFacet = -1;
  uint8_t CurrentFlipped = 0;
  std::vector<InKey> Keys;
  std::vector<uint8_t> Visited;
  std::vector<int32_t> LoopOffsets, LoopPoints, Loop, Tessellated;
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
    result.Looplets += o.Looplets;
    result.Loops += o.Loops;
    result.Errors += o.Errors;
    result.Collapsed += o.Collapsed;
    result.Inverted += o.Inverted;
    result.PredicatesFiltered += o.PredicatesFiltered;
    result.PredicatesExact += o.PredicatesExact;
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
