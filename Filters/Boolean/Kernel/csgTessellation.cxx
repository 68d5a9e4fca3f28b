// SPDX-License-Identifier: BSD-3-Clause
#include "csgTessellation.h"

#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#ifndef CALLBACK
#define CALLBACK
#endif

namespace csg
{
struct Tessellator::Internal
{
  GLUtesselator* Tess = nullptr;
  std::vector<int32_t>* Output = nullptr;
  std::vector<GLdouble> Coordinates;
  bool Failed = false;
  std::vector<Vec3>* Created = nullptr; // where crossings may add points (Overlay only)
  int32_t FirstCreated = 0;
  bool Snap = false; // a crossing takes its nearest loop point instead of failing
  std::vector<int32_t>* BoundaryOffsets = nullptr; // set in boundary-only mode
  const Vec3* Points = nullptr;                    // of the loops being run ...
  int32_t PointCount = 0;                          // ... as many as they name
  const std::vector<int32_t>* LoopOffsets = nullptr;
  const std::vector<int32_t>* LoopPoints = nullptr;
  Vec3 Normal;

  const Vec3& At(intptr_t id) const
  {
    return id < this->FirstCreated || !this->Created ? this->Points[id]
                                                     : (*this->Created)[id - this->FirstCreated];
  }

  bool Run(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
    const Vec3* points, const Vec3& normal, GLenum winding, std::vector<int32_t>& triangles);
  bool RunSnapped(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
    const Vec3* points, const Vec3& normal, std::vector<int32_t>& triangles);
};

namespace
{
using Internal = Tessellator::Internal;

void CALLBACK OnBegin(GLenum, void* data)
{
  auto* impl = static_cast<Internal*>(data);
  if (impl->BoundaryOffsets && !impl->Output->empty())
  {
    impl->BoundaryOffsets->push_back(static_cast<int32_t>(impl->Output->size()));
  }
}
void CALLBACK OnVertex(void* vertex, void* data)
{
  auto* impl = static_cast<Internal*>(data);
  impl->Output->push_back(static_cast<int32_t>(reinterpret_cast<intptr_t>(vertex)));
}
// Registering an edge-flag callback makes GLU emit plain triangles only (no fans or strips).
void CALLBACK OnEdgeFlag(GLboolean, void*) {}
/** Where edges (a, b) and (c, d) cross in the plane of `normal`, or false when they do not
 * within (a, b). A coordinate constant along either edge is taken from it exactly. */
bool Crossing(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& n, Vec3& x)
{
  const int axis = std::fabs(n.x) > std::fabs(n.y) ? (std::fabs(n.x) > std::fabs(n.z) ? 0 : 2)
                                                   : (std::fabs(n.y) > std::fabs(n.z) ? 1 : 2);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  auto cross = [&](const Vec3& p, const Vec3& q) { return p[u] * q[v] - p[v] * q[u]; };
  const double denominator = cross(b - a, d - c);
  const double t = denominator != 0 ? cross(c - a, d - c) / denominator : NAN;
  if (!(t >= 0 && t <= 1))
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    x[i] = a[i] == b[i] ? a[i] : (c[i] == d[i] ? c[i] : a[i] + t * (b[i] - a[i]));
  }
  return true;
}

/**
 * Where edges (n0, n1) and (n2, n3) cross, from their points themselves: GLU's coordinates
 * come from single-precision weights, ~1e-7 off, which would open cracks where exact inputs
 * (boxes on a grid) meet. GLU names only one edge when the other ends at points it inserted
 * itself (they carry no data): the crossing is then at a known point within GLU's error, or
 * on a loop edge through GLU's point (GLU only splits loop edges).
 */
Vec3 EdgeCrossing(const Internal& impl, void* neighbors[4], const GLdouble coordinates[3])
{
  const Vec3 glu(coordinates[0], coordinates[1], coordinates[2]);
  const auto id = [&](int k) { return reinterpret_cast<intptr_t>(neighbors[k]); };
  const Vec3 &a = impl.At(id(0)), &b = impl.At(id(1));
  Vec3 x;
  if (neighbors[2] && neighbors[3])
  {
    return Crossing(a, b, impl.At(id(2)), impl.At(id(3)), impl.Normal, x) ? x : glu;
  }
  const double tolerance =
    1e-6 * (1 + std::max({ std::fabs(glu.x), std::fabs(glu.y), std::fabs(glu.z) }));
  const Vec3* nearest = nullptr;
  double best = tolerance;
  auto consider = [&](const Vec3& p) {
    const double distance = Norm(p - glu);
    if (distance <= best)
    {
      best = distance;
      nearest = &p;
    }
  };
  for (int32_t k = 0; k < impl.PointCount; ++k)
  {
    consider(impl.Points[k]);
  }
  for (const Vec3& p : *impl.Created)
  {
    consider(p);
  }
  if (nearest)
  {
    return *nearest;
  }
  const std::vector<int32_t>& offsets = *impl.LoopOffsets;
  const std::vector<int32_t>& loops = *impl.LoopPoints;
  for (size_t l = 0; l + 1 < offsets.size(); ++l)
  {
    for (int32_t k = offsets[l]; k < offsets[l + 1]; ++k)
    {
      const Vec3& c = impl.Points[loops[k]];
      const Vec3& d = impl.Points[loops[k + 1 < offsets[l + 1] ? k + 1 : offsets[l]]];
      const Vec3 cd = d - c;
      const double along = Dot(glu - c, cd) / Dot(cd, cd);
      if (along > 0 && along < 1 && Norm(glu - c - along * cd) <= tolerance &&
        Crossing(a, b, c, d, impl.Normal, x) && Norm(x - glu) <= tolerance)
      {
        return x;
      }
    }
  }
  return glu;
}

// Called where contours meet: fine when they only share a point (pieces of one facet touching
// at a vertex), a failure when GLU would need a new point, unless the caller lets it create one.
void CALLBACK OnCombine(
  GLdouble coordinates[3], void* neighbors[4], GLfloat weights[4], void** out, void* data)
{
  auto* impl = static_cast<Internal*>(data);
  *out = neighbors[0];
  for (int k = 1; k < 4; ++k)
  {
    if (neighbors[k] && neighbors[k] != neighbors[0])
    {
      if (impl->Snap)
      {
        *out = neighbors[std::max_element(weights, weights + 4) - weights];
        return;
      }
      if (!impl->Created)
      {
        impl->Failed = true;
        return;
      }
      const intptr_t id = impl->FirstCreated + static_cast<intptr_t>(impl->Created->size());
      impl->Created->push_back(EdgeCrossing(*impl, neighbors, coordinates));
      *out = reinterpret_cast<void*>(id);
      return;
    }
  }
}

void CALLBACK OnError(GLenum, void* data)
{
  static_cast<Internal*>(data)->Failed = true;
}

using Callback = void(CALLBACK*)();

/** Coordinates in the plane of the dominant axis of `normal`, counter-clockwise around it. */
struct Projection
{
  int Axis, UAxis, VAxis;
  double Sign;
  explicit Projection(const Vec3& normal)
  {
    this->Axis = std::fabs(normal.x) > std::fabs(normal.y)
      ? (std::fabs(normal.x) > std::fabs(normal.z) ? 0 : 2)
      : (std::fabs(normal.y) > std::fabs(normal.z) ? 1 : 2);
    this->UAxis = (this->Axis + 1) % 3;
    this->VAxis = (this->Axis + 2) % 3;
    this->Sign = normal[this->Axis] < 0 ? -1.0 : 1.0;
  }
  double U(const Vec3& p) const { return p[this->UAxis]; }
  double V(const Vec3& p) const { return this->Sign * p[this->VAxis]; }
};

/**
 * Lawson flips towards the constrained Delaunay triangulation of the loops: a sweep or ear
 * clipping leaves fans of long slivers (a plate face with many holes: triangles from its
 * corners across many rims), which later booleans cut into nearly flat pieces. An edge shared by
 * two triangles is flipped when the two angles facing it sum to more than pi, which maximises the
 * smallest angle; loop edges stay. Corners carry their twin (the corner across their edge), found
 * once by sorting, and a flip mends the twins it moves: no hash tables, since most calls see a
 * handful of triangles.
 */
void FlipToDelaunay(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
  const Vec3* points, const Vec3& normal, int32_t* triangles, size_t count)
{
  if (count < 2)
  {
    return;
  }
  const Projection plane(normal);
  const size_t corners = 3 * count;
  auto next = [](size_t c) { return c % 3 == 2 ? c - 2 : c + 1; };
  auto previous = [](size_t c) { return c % 3 == 0 ? c + 2 : c - 1; };
  auto key = [](int32_t a, int32_t b) {
    const auto lo = static_cast<uint32_t>(std::min(a, b)),
               hi = static_cast<uint32_t>(std::max(a, b));
    return (static_cast<uint64_t>(lo) << 32) | hi;
  };
  // Scratch kept per thread from one facet to the next.
  thread_local std::vector<uint64_t> loopEdges;
  thread_local std::vector<std::pair<uint64_t, int32_t>> edges;
  thread_local std::vector<int32_t> twin;
  thread_local std::vector<uint8_t> fixed;
  struct Pending
  {
    size_t Corner;
    int32_t From, To; // the edge as it was pushed: a flip may have moved it since
  };
  thread_local std::vector<Pending> pending;
  loopEdges.clear();
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    for (int32_t k = loopOffsets[l]; k < loopOffsets[l + 1]; ++k)
    {
      loopEdges.push_back(
        key(loopPoints[k], loopPoints[k + 1 < loopOffsets[l + 1] ? k + 1 : loopOffsets[l]]));
    }
  }
  std::sort(loopEdges.begin(), loopEdges.end());
  edges.clear();
  for (size_t c = 0; c < corners; ++c)
  {
    edges.emplace_back(key(triangles[c], triangles[next(c)]), static_cast<int32_t>(c));
  }
  std::sort(edges.begin(), edges.end());
  twin.assign(corners, -1);
  fixed.assign(corners, 0);
  for (size_t i = 0, j = 0; i < edges.size(); i = j)
  {
    while (j < edges.size() && edges[j].first == edges[i].first)
    {
      ++j;
    }
    const bool loopEdge = std::binary_search(loopEdges.begin(), loopEdges.end(), edges[i].first);
    for (size_t k = i; k < j; ++k)
    {
      fixed[edges[k].second] = loopEdge;
    }
    // Exactly two uses in opposite directions make an interior edge; anything else stays.
    const int32_t c1 = edges[i].second, c2 = j - i == 2 ? edges[i + 1].second : -1;
    if (c2 >= 0 && triangles[c1] == triangles[next(c2)])
    {
      twin[c1] = c2;
      twin[c2] = c1;
    }
  }
  pending.clear();
  for (size_t c = 0; c < corners; ++c)
  {
    if (twin[c] > static_cast<int32_t>(c) && !fixed[c])
    {
      pending.push_back({ c, triangles[c], triangles[next(c)] });
    }
  }
  auto u = [&](int32_t p) { return plane.U(points[p]); };
  auto v = [&](int32_t p) { return plane.V(points[p]); };
  auto orient = [&](int32_t a, int32_t b, int32_t c) {
    return (u(b) - u(a)) * (v(c) - v(a)) - (v(b) - v(a)) * (u(c) - u(a));
  };
  // sin of the angle at c of (a, b, c) plus the one at d of (b, a, d), both counter-clockwise:
  // negative when they sum to more than pi (d inside the circle through a, b and c).
  auto opposedSine = [&](int32_t a, int32_t b, int32_t c, int32_t d) {
    const double cax = u(a) - u(c), cay = v(a) - v(c), cbx = u(b) - u(c), cby = v(b) - v(c);
    const double dax = u(a) - u(d), day = v(a) - v(d), dbx = u(b) - u(d), dby = v(b) - v(d);
    const double sinC = cax * cby - cay * cbx, cosC = cax * cbx + cay * cby;
    const double sinD = dbx * day - dby * dax, cosD = dbx * dax + dby * day;
    const double lengths = std::sqrt((cax * cax + cay * cay) * (cbx * cbx + cby * cby) *
      (dax * dax + day * day) * (dbx * dbx + dby * dby));
    return (sinC * cosD + cosC * sinD) / lengths;
  };
  // Is d a neighbour of c already (loops that touch themselves)? Walks c's fan both ways from
  // corner `start` at c.
  auto adjacent = [&](size_t start, int32_t d) {
    for (int direction = 0; direction < 2; ++direction)
    {
      size_t c = start;
      for (size_t steps = 0; steps < corners; ++steps)
      {
        if (triangles[next(c)] == d || triangles[previous(c)] == d)
        {
          return true;
        }
        const int32_t across = direction == 0 ? twin[previous(c)] : twin[c];
        if (across < 0)
        {
          break;
        }
        c = direction == 0 ? static_cast<size_t>(across) : next(static_cast<size_t>(across));
        if (c == start)
        {
          return false;
        }
      }
    }
    return false;
  };
  // Each flip raises the sorted angle vector, so this ends; the cap guards rounding cycles.
  for (size_t flips = 0; !pending.empty() && flips < 20 * count;)
  {
    const Pending e = pending.back();
    pending.pop_back();
    const size_t ab = e.Corner;
    if (triangles[ab] != e.From || triangles[next(ab)] != e.To || twin[ab] < 0)
    {
      continue; // moved by a flip, which pushed it again where it went
    }
    const size_t ba = static_cast<size_t>(twin[ab]);
    const size_t bc = next(ab), ca = next(bc), ad = next(ba), db = next(ad);
    const int32_t a = e.From, b = e.To, c = triangles[ca], d = triangles[db];
    if (c == d || !(opposedSine(a, b, c, d) < -1e-9) || !(orient(d, b, c) > 0) ||
      !(orient(c, a, d) > 0) || adjacent(ca, d))
    {
      continue;
    }
    // (a, b, c) and (b, a, d) become (d, b, c) and (c, a, d); the outer edges keep their twins.
    const int32_t outerTwin[4] = { twin[db], twin[bc], twin[ca], twin[ad] };
    const uint8_t outerFixed[4] = { fixed[db], fixed[bc], fixed[ca], fixed[ad] };
    const size_t t1 = ab / 3 * 3, t2 = ba / 3 * 3;
    triangles[t1] = d, triangles[t1 + 1] = b, triangles[t1 + 2] = c;
    triangles[t2] = c, triangles[t2 + 1] = a, triangles[t2 + 2] = d;
    const size_t outer[4] = { t1, t1 + 1, t2, t2 + 1 };
    for (int k = 0; k < 4; ++k)
    {
      twin[outer[k]] = outerTwin[k];
      fixed[outer[k]] = outerFixed[k];
      if (outerTwin[k] >= 0)
      {
        twin[outerTwin[k]] = static_cast<int32_t>(outer[k]);
        if (!outerFixed[k])
        {
          pending.push_back({ outer[k], triangles[outer[k]], triangles[next(outer[k])] });
        }
      }
    }
    twin[t1 + 2] = static_cast<int32_t>(t2 + 2);
    twin[t2 + 2] = static_cast<int32_t>(t1 + 2);
    fixed[t1 + 2] = fixed[t2 + 2] = 0;
    ++flips;
  }
}

/**
 * Ear clipping of one simple loop, projected on the plane of its dominant normal axis: most
 * output loops are small (an input facet cut once or twice), where this is far cheaper than a
 * sweep. False when no ear is found (a degenerate loop), for the general tessellator to take.
 */
bool ClipEars(const int32_t* loop, int32_t count, const Vec3* points, const Vec3& normal,
  std::vector<int32_t>& triangles)
{
  const Projection plane(normal);
  int32_t ring[64];
  double x[64], y[64];
  for (int32_t k = 0; k < count; ++k)
  {
    ring[k] = k;
    x[k] = plane.U(points[loop[k]]);
    y[k] = plane.V(points[loop[k]]);
  }
  auto cross = [&](int32_t a, int32_t b, int32_t c) {
    return (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
  };
  const size_t before = triangles.size();
  for (int32_t n = count; n > 3;)
  {
    bool clipped = false;
    for (int32_t i = 0; i < n && !clipped; ++i)
    {
      const int32_t a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
      if (!(cross(a, b, c) > 0))
      {
        continue;
      }
      bool empty = true; // no other corner inside or on the ear
      for (int32_t k = 0; k < n && empty; ++k)
      {
        const int32_t p = ring[k];
        if (p != a && p != b && p != c && loop[p] != loop[a] && loop[p] != loop[b] &&
          loop[p] != loop[c])
        {
          empty = !(cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0);
        }
      }
      if (empty)
      {
        triangles.insert(triangles.end(), { loop[a], loop[b], loop[c] });
        for (int32_t k = i; k + 1 < n; ++k)
        {
          ring[k] = ring[k + 1];
        }
        --n;
        clipped = true;
      }
    }
    if (!clipped)
    {
      triangles.resize(before);
      return false;
    }
  }
  if (!(cross(ring[0], ring[1], ring[2]) > 0))
  {
    triangles.resize(before);
    return false;
  }
  triangles.insert(triangles.end(), { loop[ring[0]], loop[ring[1]], loop[ring[2]] });
  return true;
}
}

Tessellator::Tessellator()
  : Impl(new Internal)
{
  this->Impl->Tess = gluNewTess();
  GLUtesselator* tess = this->Impl->Tess;
  gluTessCallback(tess, GLU_TESS_BEGIN_DATA, reinterpret_cast<Callback>(&OnBegin));
  gluTessCallback(tess, GLU_TESS_VERTEX_DATA, reinterpret_cast<Callback>(&OnVertex));
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<Callback>(&OnEdgeFlag));
  gluTessCallback(tess, GLU_TESS_COMBINE_DATA, reinterpret_cast<Callback>(&OnCombine));
  gluTessCallback(tess, GLU_TESS_ERROR_DATA, reinterpret_cast<Callback>(&OnError));
}

Tessellator::~Tessellator()
{
  gluDeleteTess(this->Impl->Tess);
  delete this->Impl;
}

bool Tessellator::Tessellate(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const Vec3* points, const Vec3& normal,
  std::vector<int32_t>& triangles)
{
  const size_t before = triangles.size();
  const int32_t count = loopOffsets.size() == 2 ? loopOffsets[1] - loopOffsets[0] : 0;
  this->Impl->Created = nullptr;
  if (!(count >= 3 && count <= 64 &&
        ClipEars(&loopPoints[loopOffsets[0]], count, points, normal, triangles)) &&
    !this->Impl->Run(
      loopOffsets, loopPoints, points, normal, GLU_TESS_WINDING_POSITIVE, triangles) &&
    !this->Impl->RunSnapped(loopOffsets, loopPoints, points, normal, triangles))
  {
    return false;
  }
  FlipToDelaunay(loopOffsets, loopPoints, points, normal, triangles.data() + before,
    (triangles.size() - before) / 3);
  return true;
}

bool Tessellator::Overlay(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const Vec3* points, const Vec3& normal, bool negative,
  int32_t firstCreated, std::vector<Vec3>& created, std::vector<int32_t>& boundaryOffsets,
  std::vector<int32_t>& boundaryPoints)
{
  Internal& impl = *this->Impl;
  impl.Created = &created;
  impl.FirstCreated = firstCreated;
  boundaryOffsets.assign(1, 0);
  boundaryPoints.clear();
  impl.BoundaryOffsets = &boundaryOffsets;
  gluTessProperty(impl.Tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
  const bool ok = impl.Run(loopOffsets, loopPoints, points, normal,
    negative ? GLU_TESS_WINDING_NEGATIVE : GLU_TESS_WINDING_POSITIVE, boundaryPoints);
  gluTessProperty(impl.Tess, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
  impl.Created = nullptr;
  impl.BoundaryOffsets = nullptr;
  if (!boundaryPoints.empty())
  {
    boundaryOffsets.push_back(static_cast<int32_t>(boundaryPoints.size()));
  }
  return ok;
}

bool Tessellator::Internal::Run(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const Vec3* points, const Vec3& normal, GLenum winding,
  std::vector<int32_t>& triangles)
{
  this->Output = &triangles;
  this->Failed = false;
  this->Points = points;
  this->LoopOffsets = &loopOffsets;
  this->LoopPoints = &loopPoints;
  this->PointCount =
    loopPoints.empty() ? 0 : 1 + *std::max_element(loopPoints.begin(), loopPoints.end());
  this->Normal = normal;
  // GLU keeps pointers to the coordinates until gluTessEndPolygon: size them once.
  this->Coordinates.resize(3 * loopPoints.size());
  const size_t before = triangles.size();
  gluTessProperty(this->Tess, GLU_TESS_WINDING_RULE, winding);
  gluTessNormal(this->Tess, normal.x, normal.y, normal.z);
  gluTessBeginPolygon(this->Tess, this);
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    gluTessBeginContour(this->Tess);
    for (int32_t k = loopOffsets[l]; k < loopOffsets[l + 1]; ++k)
    {
      const Vec3& p = points[loopPoints[k]];
      GLdouble* c = &this->Coordinates[3 * k];
      c[0] = p.x;
      c[1] = p.y;
      c[2] = p.z;
      gluTessVertex(this->Tess, c, reinterpret_cast<void*>(static_cast<intptr_t>(loopPoints[k])));
    }
    gluTessEndContour(this->Tess);
  }
  gluTessEndPolygon(this->Tess);
  if (this->Failed || (!this->BoundaryOffsets && (triangles.size() - before) % 3 != 0))
  {
    triangles.resize(before);
    return false;
  }
  return true;
}

/**
 * Loops that cross by a rounding error (the working frame's positions of nearly coincident
 * points) make GLU ask for a new point, which an output facet cannot have: the crossing then
 * takes the nearest loop point, triangles that lose their area are dropped, and the result
 * stands only if it covers the loops' area with triangles of one orientation.
 */
bool Tessellator::Internal::RunSnapped(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const Vec3* points, const Vec3& normal,
  std::vector<int32_t>& triangles)
{
  const size_t before = triangles.size();
  this->Snap = true;
  const bool ok =
    this->Run(loopOffsets, loopPoints, points, normal, GLU_TESS_WINDING_POSITIVE, triangles);
  this->Snap = false;
  if (!ok)
  {
    return false;
  }
  double loops = 0, covered = 0;
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    const Vec3& a = points[loopPoints[loopOffsets[l]]];
    for (int32_t k = loopOffsets[l] + 1; k + 1 < loopOffsets[l + 1]; ++k)
    {
      loops += Dot(Cross(points[loopPoints[k]] - a, points[loopPoints[k + 1]] - a), normal);
    }
  }
  size_t kept = before;
  for (size_t t = before; t < triangles.size(); t += 3)
  {
    const int32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
    if (a == b || b == c || c == a)
    {
      continue;
    }
    const double doubled = Dot(Cross(points[b] - points[a], points[c] - points[a]), normal);
    if (doubled < 0)
    {
      triangles.resize(before);
      return false;
    }
    covered += doubled;
    triangles[kept++] = a;
    triangles[kept++] = b;
    triangles[kept++] = c;
  }
  triangles.resize(kept);
  if (!(std::fabs(covered - loops) <= 1e-9 * std::fabs(loops)))
  {
    triangles.resize(before);
    return false;
  }
  return true;
}

namespace
{
/**
 * The boundary of facets `group` of `mesh` as loops over local point ids (`local` maps them
 * back): the directed edges whose reverse the group does not use. False when they do not
 * chain into closed loops.
 */
bool RegionLoops(const Mesh& mesh, const int64_t* group, size_t count, std::vector<int64_t>& local,
  std::vector<int32_t>& loopOffsets, std::vector<int32_t>& loopPoints)
{
  struct Edge
  {
    int64_t Lo, Hi;
    int Direction; // +1 walked Lo -> Hi, -1 Hi -> Lo
  };
  std::vector<Edge> edges;
  for (size_t g = 0; g < count; ++g)
  {
    const int64_t begin = mesh.FacetOffsets[group[g]], end = mesh.FacetOffsets[group[g] + 1];
    for (int64_t k = begin; k < end; ++k)
    {
      const int64_t a = mesh.FacetVertices[k], b = mesh.FacetVertices[k + 1 < end ? k + 1 : begin];
      edges.push_back({ std::min(a, b), std::max(a, b), a < b ? 1 : -1 });
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const Edge& x, const Edge& y) { return x.Lo != y.Lo ? x.Lo < y.Lo : x.Hi < y.Hi; });
  std::vector<std::pair<int64_t, int64_t>> boundary; // (from, to), sorted by from
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    int net = 0;
    for (; j < edges.size() && edges[j].Lo == edges[i].Lo && edges[j].Hi == edges[i].Hi; ++j)
    {
      net += edges[j].Direction;
    }
    for (; net > 0; --net)
    {
      boundary.emplace_back(edges[i].Lo, edges[i].Hi);
    }
    for (; net < 0; ++net)
    {
      boundary.emplace_back(edges[i].Hi, edges[i].Lo);
    }
    i = j;
  }
  std::sort(boundary.begin(), boundary.end());
  std::vector<uint8_t> used(boundary.size(), 0);
  local.clear();
  loopOffsets.assign(1, 0);
  loopPoints.clear();
  std::unordered_map<int64_t, int32_t> ids;
  auto localId = [&](int64_t point) {
    const auto inserted = ids.emplace(point, static_cast<int32_t>(local.size()));
    if (inserted.second)
    {
      local.push_back(point);
    }
    return inserted.first->second;
  };
  for (size_t start = 0; start < boundary.size(); ++start)
  {
    // Where loops touch at a point, any unused way out gives loops of the same region.
    for (size_t e = start; !used[e];)
    {
      used[e] = 1;
      loopPoints.push_back(localId(boundary[e].first));
      const int64_t to = boundary[e].second;
      auto next = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(to, INT64_MIN));
      while (next != boundary.end() && next->first == to && used[next - boundary.begin()])
      {
        ++next;
      }
      if (next == boundary.end() || next->first != to)
      {
        if (to != boundary[start].first)
        {
          return false;
        }
        break;
      }
      e = static_cast<size_t>(next - boundary.begin());
    }
    if (static_cast<int32_t>(loopPoints.size()) > loopOffsets.back())
    {
      loopOffsets.push_back(static_cast<int32_t>(loopPoints.size()));
    }
  }
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    if (loopOffsets[l + 1] - loopOffsets[l] < 3)
    {
      return false;
    }
  }
  return loopOffsets.size() > 1;
}
}

/** Whether the triangles' edges are the loops' edges once each, and the others pairs of
 * opposite edges: a tessellation may not leave out a loop point where the loop runs straight. */
bool BoundedByLoops(const std::vector<int32_t>& triangles, const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints)
{
  std::vector<std::pair<int32_t, int32_t>> open, loops;
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    for (size_t k = 0; k < 3; ++k)
    {
      open.emplace_back(triangles[t + k], triangles[t + (k + 1) % 3]);
    }
  }
  std::sort(open.begin(), open.end());
  std::vector<std::pair<int32_t, int32_t>> unpaired;
  for (const auto& e : open)
  {
    if (!std::binary_search(open.begin(), open.end(), std::make_pair(e.second, e.first)))
    {
      unpaired.push_back(e);
    }
  }
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    for (int32_t k = loopOffsets[l]; k < loopOffsets[l + 1]; ++k)
    {
      loops.emplace_back(
        loopPoints[k], loopPoints[k + 1 < loopOffsets[l + 1] ? k + 1 : loopOffsets[l]]);
    }
  }
  std::sort(loops.begin(), loops.end());
  return unpaired == loops;
}

std::vector<int64_t> RetessellateRegions(Mesh& mesh, const std::vector<int64_t>& labels)
{
  const int64_t facets = mesh.GetNumberOfFacets();
  std::vector<int64_t> order(facets);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](int64_t a, int64_t b) { return labels[a] < labels[b]; });

  Mesh out;
  out.Points = mesh.Points;
  std::vector<int64_t> from;
  auto copyFacet = [&](int64_t f) {
    out.AddFacet(mesh.FacetVertices.begin() + mesh.FacetOffsets[f],
      mesh.FacetVertices.begin() + mesh.FacetOffsets[f + 1]);
    from.push_back(f);
  };
  Tessellator tessellator;
  std::vector<int64_t> local;
  std::vector<int32_t> loopOffsets, loopPoints, triangles;
  std::vector<Vec3> points;
  for (int64_t i = 0; i < facets;)
  {
    int64_t j = i + 1;
    while (j < facets && labels[order[j]] == labels[order[i]])
    {
      ++j;
    }
    const int64_t* group = &order[i];
    const size_t count = static_cast<size_t>(j - i);
    i = j;
    if (count == 1 || !RegionLoops(mesh, group, count, local, loopOffsets, loopPoints))
    {
      std::for_each(group, group + count, copyFacet);
      continue;
    }
    points.resize(local.size());
    for (size_t p = 0; p < local.size(); ++p)
    {
      points[p] = Vec3(&mesh.Points[3 * local[p]]);
    }
    // The region's normal and area from its facets (Newell), which the new ones must cover.
    Vec3 normal;
    for (size_t g = 0; g < count; ++g)
    {
      const int64_t begin = mesh.FacetOffsets[group[g]], end = mesh.FacetOffsets[group[g] + 1];
      const Vec3 a(&mesh.Points[3 * mesh.FacetVertices[begin]]);
      for (int64_t k = begin + 1; k + 1 < end; ++k)
      {
        normal = normal +
          Cross(Vec3(&mesh.Points[3 * mesh.FacetVertices[k]]) - a,
            Vec3(&mesh.Points[3 * mesh.FacetVertices[k + 1]]) - a);
      }
    }
    const double area = Norm(normal);
    normal = Normalized(normal);
    triangles.clear();
    bool covers =
      area > 0 && tessellator.Tessellate(loopOffsets, loopPoints, points.data(), normal, triangles);
    double sum = 0;
    for (size_t t = 0; covers && t < triangles.size(); t += 3)
    {
      const Vec3& a = points[triangles[t]];
      const double doubled =
        Dot(Cross(points[triangles[t + 1]] - a, points[triangles[t + 2]] - a), normal);
      covers = doubled >= 0;
      sum += doubled;
    }
    if (!covers || std::fabs(sum - area) > 1e-9 * area ||
      !BoundedByLoops(triangles, loopOffsets, loopPoints))
    {
      std::for_each(group, group + count, copyFacet);
      continue;
    }
    for (size_t t = 0; t < triangles.size(); t += 3)
    {
      out.AddFacet({ local[triangles[t]], local[triangles[t + 1]], local[triangles[t + 2]] });
      from.push_back(group[0]);
    }
  }

  // Points inside merged regions are no longer used.
  std::vector<int64_t> renumber(mesh.GetNumberOfPoints(), -1);
  mesh.Points.clear();
  for (int64_t& id : out.FacetVertices)
  {
    if (renumber[id] < 0)
    {
      renumber[id] = mesh.GetNumberOfPoints();
      mesh.Points.insert(
        mesh.Points.end(), out.Points.begin() + 3 * id, out.Points.begin() + 3 * id + 3);
    }
    id = renumber[id];
  }
  mesh.FacetOffsets = std::move(out.FacetOffsets);
  mesh.FacetVertices = std::move(out.FacetVertices);
  return from;
}
}
