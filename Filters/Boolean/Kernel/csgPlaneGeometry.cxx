// SPDX-License-Identifier: BSD-3-Clause
#include "csgPlaneGeometry.h"

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace csg
{
SnapGrid SnapGrid::Fit(const Box& box)
{
  double half = 0, farthest = 0;
  for (int i = 0; i < 3; ++i)
  {
    half = std::max(half, 0.5 * (box.hi[i] - box.lo[i]));
    farthest = std::max({ farthest, std::fabs(box.lo[i]), std::fabs(box.hi[i]) });
  }
  // half <= 2^halfExponent and farthest <= 2^farExponent (frexp's mantissa is below 1).
  int halfExponent = 0, farExponent = 0;
  std::frexp(half, &halfExponent);
  std::frexp(farthest, &farExponent);
  SnapGrid grid;
  // Steps: at most 2^(GridBits-1) from the centre to the box's side, and every scaled
  // coordinate below 2^53, so that grid points are doubles.
  grid.Exponent = 53 - farExponent;
  if (half > 0)
  {
    grid.Exponent = std::min(grid.Exponent, GridBits - 1 - halfExponent);
  }
  const Vec3 centre = box.Center();
  for (int i = 0; i < 3; ++i)
  {
    grid.Origin[i] = std::nearbyint(std::ldexp(centre[i], grid.Exponent));
  }
  return grid;
}

GridPoint SnapGrid::Snap(const Vec3& p) const
{
  GridPoint q;
  for (int i = 0; i < 3; ++i)
  {
    q.x[i] = std::llrint(std::ldexp(p[i], this->Exponent) - this->Origin[i]);
  }
  return q;
}

Vec3 SnapGrid::ToWorld(const GridPoint& p) const
{
  Vec3 w;
  for (int i = 0; i < 3; ++i)
  {
    w[i] = std::ldexp(static_cast<double>(p.x[i]) + this->Origin[i], -this->Exponent);
  }
  return w;
}

Vec3 SnapGrid::ToWorld(const double numerator[3], double w) const
{
  Vec3 x;
  for (int i = 0; i < 3; ++i)
  {
    x[i] = std::ldexp(numerator[i] / w + this->Origin[i], -this->Exponent);
  }
  return x;
}

IntPlane PlaneThrough(const GridPoint& a, const GridPoint& b, const GridPoint& c, int mesh)
{
  Int128 u[3], v[3];
  for (int i = 0; i < 3; ++i)
  {
    u[i] = b.x[i] - a.x[i];
    v[i] = c.x[i] - a.x[i];
  }
  IntPlane plane;
  plane.n[0] = u[1] * v[2] - u[2] * v[1];
  plane.n[1] = u[2] * v[0] - u[0] * v[2];
  plane.n[2] = u[0] * v[1] - u[1] * v[0];
  plane.d = -(plane.n[0] * a.x[0] + plane.n[1] * a.x[1] + plane.n[2] * a.x[2]);
  plane.Mesh = mesh;
  plane.Round();
  return plane;
}

IntPlane AxisPlane(int axis, int64_t position)
{
  IntPlane plane;
  plane.n[axis] = 1;
  plane.d = -static_cast<Int128>(position);
  plane.Round();
  return plane;
}

int DominantAxis(const IntPlane& facet)
{
  auto magnitude = [&](int i) { return facet.n[i] < 0 ? -facet.n[i] : facet.n[i]; };
  int axis = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (magnitude(i) > magnitude(axis))
    {
      axis = i;
    }
  }
  return axis;
}

IntPlane AxisEdgePlane(const GridPoint& a, const GridPoint& b, int axis, int mesh)
{
  const Int128 t[3] = { b.x[0] - a.x[0], b.x[1] - a.x[1], b.x[2] - a.x[2] };
  const int k1 = (axis + 1) % 3, k2 = (axis + 2) % 3;
  IntPlane plane;
  plane.n[k1] = t[k2];
  plane.n[k2] = -t[k1];
  plane.d = -(plane.n[k1] * a.x[k1] + plane.n[k2] * a.x[k2]);
  plane.Mesh = mesh;
  plane.Round();
  return plane;
}

IntPlane EdgePlane(const GridPoint& a, const GridPoint& b, const IntPlane& facet)
{
  // (b - a) x e_k points out of the facet when the facet's normal has n_k > 0:
  // ((b-a) x e_k).(n x (b-a)) = -|b-a|^2 n_k for an edge in the facet.
  const int k = DominantAxis(facet);
  return facet.n[k] > 0 ? AxisEdgePlane(a, b, k, facet.Mesh) : AxisEdgePlane(b, a, k, facet.Mesh);
}

int PerturbedSide(const IntPlane& plane, const GridPoint& p, int pointMesh)
{
  const int side = Side(plane, p);
  if (side != 0 || pointMesh == plane.Mesh)
  {
    return side;
  }
  // The value moves by (eps_point - eps_plane) (n . v); the larger epsilon, the lower input.
  const int leading = plane.Mesh < 0 || (pointMesh >= 0 && pointMesh < plane.Mesh) ? 1 : -1;
  for (int i = 0; i < 3; ++i)
  {
    if (plane.n[i] != 0)
    {
      return leading * Sign(plane.n[i]);
    }
  }
  return 0;
}

PolygonShape ClassifyPolygon(const GridPoint* corners, int count)
{
  const GridPoint& o = corners[0];
  if (count == 3)
  {
    return PlaneThrough(o, corners[1], corners[2], -1).Degenerate() ? PolygonShape::ZeroArea
                                                                    : PolygonShape::Convex;
  }
  // Two corners spanning a plane with corner 0, if any.
  IntPlane plane;
  for (int k = 1; k < count && plane.Degenerate(); ++k)
  {
    for (int j = k + 1; j < count && plane.Degenerate(); ++j)
    {
      plane = PlaneThrough(o, corners[k], corners[j], -1);
    }
  }
  if (plane.Degenerate())
  {
    return PolygonShape::ZeroArea;
  }
  for (int k = 0; k < count; ++k)
  {
    if (Side(plane, corners[k]) != 0)
    {
      return PolygonShape::NotPlanar;
    }
  }
  // In the projection along the dominant axis: twice the signed area, each corner's turn,
  // and how often the edges' directions change sign along each projected axis (twice per
  // axis at most for one convex turn: a loop winding twice around turns one way too).
  const int k = DominantAxis(plane);
  const int u = (k + 1) % 3, w = (k + 2) % 3;
  auto edge = [&](int i, int axis) {
    return static_cast<Int128>(corners[(i + 1) % count].x[axis]) - corners[i].x[axis];
  };
  Int128 area = 0;
  for (int i = 0; i < count; ++i)
  {
    const GridPoint& a = corners[i];
    const GridPoint& b = corners[(i + 1) % count];
    area += static_cast<Int128>(a.x[u]) * b.x[w] - static_cast<Int128>(a.x[w]) * b.x[u];
  }
  if (area == 0)
  {
    return PolygonShape::PlanarNotConvex;
  }
  int changes[2] = { 0, 0 }, last[2] = { 0, 0 };
  for (int i = 0; i < count; ++i)
  {
    const int j = (i + 1) % count;
    const Int128 turn = edge(i, u) * edge(j, w) - edge(i, w) * edge(j, u);
    const Int128 along = edge(i, u) * edge(j, u) + edge(i, w) * edge(j, w);
    if (Sign(turn) == -Sign(area) || (turn == 0 && along <= 0))
    {
      return PolygonShape::PlanarNotConvex; // a reflex corner, a spike or a repeated corner
    }
    for (int axis = 0; axis < 2; ++axis)
    {
      const int sign = Sign(edge(i, axis == 0 ? u : w));
      if (sign != 0)
      {
        changes[axis] += last[axis] != 0 && sign != last[axis];
        last[axis] = sign;
      }
    }
  }
  return changes[0] <= 2 && changes[1] <= 2 ? PolygonShape::Convex : PolygonShape::PlanarNotConvex;
}

std::vector<size_t> OrderAboutEdge(const GridPoint& a, const GridPoint& b,
  const std::vector<const IntPlane*>& facets, const std::vector<uint8_t>& forward)
{
  // n x axis is below 2^125 (normals below 2^83, the axis below 2^41); products of two, and
  // with the axis, below 2^300.
  using Wide = boost::multiprecision::int512_t;
  using Direction = std::array<Wide, 3>;
  Direction axis;
  for (int i = 0; i < 3; ++i)
  {
    axis[i] = b.x[i] - a.x[i];
  }
  std::vector<Direction> into(facets.size());
  for (size_t k = 0; k < facets.size(); ++k)
  {
    const Int128* n = facets[k]->n;
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3, l = (i + 2) % 3;
      const Wide w = Wide(n[j]) * axis[l] - Wide(n[l]) * axis[j];
      into[k][i] = forward[k] ? w : -w;
    }
  }
  // The sign of axis . (p x q): q counter-clockwise from p, less than half a turn.
  auto turn = [&](const Direction& p, const Direction& q) {
    Wide sum = 0;
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3, l = (i + 2) % 3;
      sum += axis[i] * (p[j] * q[l] - p[l] * q[j]);
    }
    return Sign(sum);
  };
  // 0 from the first direction up to half a turn (excluded), 1 beyond.
  auto half = [&](const Direction& w) {
    const int s = turn(into[0], w);
    const Wide along = into[0][0] * w[0] + into[0][1] * w[1] + into[0][2] * w[2];
    return s > 0 || (s == 0 && along > 0) ? 0 : 1;
  };
  std::vector<int> halves(facets.size());
  for (size_t k = 0; k < facets.size(); ++k)
  {
    halves[k] = half(into[k]);
  }
  std::vector<size_t> order(facets.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t p, size_t q) {
    return halves[p] != halves[q] ? halves[p] < halves[q] : turn(into[p], into[q]) > 0;
  });
  return order;
}
}
