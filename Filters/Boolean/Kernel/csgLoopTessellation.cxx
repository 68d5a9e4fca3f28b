// SPDX-License-Identifier: BSD-3-Clause
#include "csgLoopTessellation.h"

#include "csgCoplanarPredicates.h"
#include "csgExactPredicates.h"
#include "csgExactTriangulation.h"
#include "csgVertexClassification.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <iterator>
#include <utility>

namespace csg
{
namespace
{
/** Whether the loop turns left around n at every corner, on the output positions. */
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

using Edge = std::pair<int32_t, int32_t>;

/** Directed edges (a, b), each cancelled by one (b, a), sorted: what a surface's boundary
 * walks. */
std::vector<Edge> Boundary(std::vector<Edge> edges)
{
  std::sort(edges.begin(), edges.end());
  std::vector<Edge> left;
  for (auto run = edges.begin(); run != edges.end();)
  {
    const auto runEnd = std::upper_bound(run, edges.end(), *run);
    const auto reverse =
      std::equal_range(edges.begin(), edges.end(), Edge{ run->second, run->first });
    // Of k uses and r reverses, |k - r| remain in the direction used more.
    if (runEnd - run > reverse.second - reverse.first && run->first != run->second)
    {
      left.push_back(*run);
    }
    run = runEnd;
  }
  return left;
}

/** The directed edges the loops walk, each corner as `id` gives it. */
template <class Id>
std::vector<Edge> LoopEdges(
  const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints, Id id)
{
  std::vector<Edge> edges;
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    const int32_t begin = loopOffsets[l], end = loopOffsets[l + 1];
    for (int32_t k = begin; k < end; ++k)
    {
      edges.emplace_back(id(loopPoints[k]), id(loopPoints[k + 1 < end ? k + 1 : begin]));
    }
  }
  return edges;
}

void AddTriangleEdges(const int32_t* triangle, std::vector<Edge>& edges)
{
  for (int k = 0; k < 3; ++k)
  {
    edges.emplace_back(triangle[k], triangle[(k + 1) % 3]);
  }
}

/** Whether the triangles have the loops' boundary: a tessellation that lost part of it (a
 * fin of no area) does not. */
bool SameBoundary(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
  const std::vector<int32_t>& triangles)
{
  std::vector<Edge> tiles;
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    AddTriangleEdges(&triangles[t], tiles);
  }
  return Boundary(LoopEdges(loopOffsets, loopPoints, [](int32_t id) { return id; })) ==
    Boundary(tiles);
}
}

void LoopTessellator::Emit(int32_t facet, bool flipped, std::vector<int32_t>& loopOffsets,
  std::vector<int32_t>& loopPoints, std::vector<int32_t>& unmergedOffsets,
  std::vector<int32_t>& unmergedPoints, FacetOutput& out)
{
  // The buffers are the caller's, swapped in and back out.
  this->CurrentFacet = facet;
  this->CurrentFlipped = flipped ? 1 : 0;
  this->LoopOffsets.swap(loopOffsets);
  this->LoopPoints.swap(loopPoints);
  this->UnmergedOffsets.swap(unmergedOffsets);
  this->UnmergedPoints.swap(unmergedPoints);
  this->EmitLoops(facet, flipped, out);
  this->LoopOffsets.swap(loopOffsets);
  this->LoopPoints.swap(loopPoints);
  this->UnmergedOffsets.swap(unmergedOffsets);
  this->UnmergedPoints.swap(unmergedPoints);
}

/** A single loop that is a triangle or strictly convex, output directly; false otherwise. */
bool LoopTessellator::EmitConvex(const Vec3& normal, FacetOutput& out)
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
int LoopTessellator::Straight(int32_t a, int32_t b, int32_t c, bool& collinear) const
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
bool LoopTessellator::CollinearBeforeRounding(int32_t a, int32_t b, int32_t c) const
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
  return Collinear(ExactVertex(this->T, this->Vertices[a]), ExactVertex(this->T, this->Vertices[b]),
    ExactVertex(this->T, this->Vertices[c]));
}

/**
 * Cuts the fins off the loops (a corner B whose neighbours A and C are on its line
 * and on one side of it: the rounding flattened a sliver there). Each goes out as the
 * triangle A, B, C without area, which walks A -> B -> C as the loop did and C -> A against
 * the loop left: the boundary is kept, the fin counted.
 */
void LoopTessellator::CutFins(FacetOutput& out)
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
bool LoopTessellator::ResolveTouches(FacetOutput& out)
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

void LoopTessellator::AddLoops(FacetOutput& out)
{
  for (size_t l = 0; l + 1 < this->LoopOffsets.size(); ++l)
  {
    this->AddPolygon(&this->LoopPoints[this->LoopOffsets[l]],
      this->LoopOffsets[l + 1] - this->LoopOffsets[l], out);
  }
}

void LoopTessellator::EmitLoops(int32_t facet, bool flipped, FacetOutput& out)
{
  // On output positions in grid steps, finer than the input frame's doubles: points that round
  // to one double there may give triangles of no area, which the topology pass takes back in
  // as they are.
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
bool LoopTessellator::TessellateUnmerged(const Vec3& normal, FacetOutput& out)
{
  this->Tessellated.clear();
  if (!TriangulateWindingExactly(
        this->UnmergedOffsets, this->UnmergedPoints,
        [&](int32_t id) { return ExactVertex(this->T, this->Vertices[id]); }, normal, false, false,
        this->Tessellated))
  {
    return false;
  }
  std::vector<Edge> tileEdges;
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
    AddTriangleEdges(triangle, tileEdges);
  }
  // What the tiles' boundary lacks of the loops' (pieces of no area once rounded, and edges
  // walked in pieces through a point on them): cycles, each closed by a polygon.
  const std::vector<Edge> loops = Boundary(LoopEdges(this->UnmergedOffsets, this->UnmergedPoints,
                            [&](int32_t id) { return this->Same[id]; })),
                          tiles = Boundary(tileEdges);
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
      auto next = std::lower_bound(gaps.begin(), gaps.end(), Edge{ this->Loop.back(), INT32_MIN });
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

void LoopTessellator::AddPolygon(const int32_t* ids, size_t count, FacetOutput& out) const
{
  out.Vertices.insert(out.Vertices.end(), ids, ids + count);
  out.Offsets.push_back(static_cast<int32_t>(out.Vertices.size()));
  out.Facet.push_back(this->CurrentFacet);
  out.Flipped.push_back(this->CurrentFlipped);
}
}
