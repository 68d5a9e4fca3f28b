// SPDX-License-Identifier: BSD-3-Clause
#include "csgCoplanarPredicates.h"

#include "csgHomogeneous.h"

#include <algorithm>
#include <cmath>

namespace csg
{
namespace
{
// Products of three homogeneous coordinates outgrow 512 bits.
using Big = boost::multiprecision::cpp_int;

/** The homogeneous coordinates in unbounded integers. */
void Coordinates(const ImplicitPoint& x, Big (&h)[4])
{
  Int512 wide[4];
  ExactHomogeneous(x, wide);
  for (int j = 0; j < 4; ++j)
  {
    h[j] = Big(wide[j]);
  }
}

/** (u, v, w) of the vertex projected along `axis`. */
void Projected(const ImplicitPoint& x, int axis, Big (&p)[3])
{
  Big h[4];
  Coordinates(x, h);
  p[0] = h[(axis + 1) % 3];
  p[1] = h[(axis + 2) % 3];
  p[2] = h[3];
}

void CrossProduct(const Big (&a)[3], const Big (&b)[3], Big (&c)[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

Big Unbounded(Int128 x)
{
  return Big(Wide(x));
}

Int128 Magnitude(Int128 x)
{
  return x < 0 ? -x : x;
}
}

LatticePoint ToLattice(const Vec3& steps)
{
  const double scale = std::ldexp(1.0, PositionFractionBits);
  return { static_cast<int64_t>(steps.x * scale), static_cast<int64_t>(steps.y * scale),
    static_cast<int64_t>(steps.z * scale) };
}

int RoundedOrientation(
  const LatticePoint& a, const LatticePoint& b, const LatticePoint& c, int axis)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const Int128 bu = b[u] - a[u], bv = b[v] - a[v], cu = c[u] - a[u], cv = c[v] - a[v];
  const Int128 cross = bu * cv - bv * cu;
  // Each difference moves by one unit at most.
  const Int128 reach =
    2 * std::max(Magnitude(bu), Magnitude(bv)) + 2 * std::max(Magnitude(cu), Magnitude(cv)) + 2;
  return Magnitude(cross) > reach ? Sign(cross) : 0;
}

bool Collinear(const ImplicitPoint& a, const ImplicitPoint& b, const ImplicitPoint& c)
{
  // Rank 2 at most: every 3 x 3 minor of the rows (x, y, z, w) is zero.
  Big rows[3][4];
  Coordinates(a, rows[0]);
  Coordinates(b, rows[1]);
  Coordinates(c, rows[2]);
  for (int skip = 0; skip < 4; ++skip)
  {
    Big m[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0, k = 0; j < 4; ++j)
      {
        if (j != skip)
        {
          m[i][k++] = rows[i][j];
        }
      }
    }
    if (Det3(m) != 0)
    {
      return false;
    }
  }
  return true;
}

int Orientation(const ImplicitPoint& a, const ImplicitPoint& b, const ImplicitPoint& c, int axis)
{
  // det(rows (u, v, w)) is the orientation of the points (u, v) / w times w_a w_b w_c.
  Big rows[3][3];
  Projected(a, axis, rows[0]);
  Projected(b, axis, rows[1]);
  Projected(c, axis, rows[2]);
  return Sign(Det3(rows)) * Sign(rows[0][2]) * Sign(rows[1][2]) * Sign(rows[2][2]);
}

Vec3 RoundedCrossing(const ImplicitPoint& a, const ImplicitPoint& b, const ImplicitPoint& c,
  const ImplicitPoint& d, const IntPlane& plane)
{
  // In the projection along the plane's dominant axis, lines and their meeting point are cross
  // products of homogeneous points; the point is lifted back onto the plane.
  const int axis = DominantAxis(plane), u = (axis + 1) % 3, v = (axis + 2) % 3;
  Big pa[3], pb[3], pc[3], pd[3], ab[3], cd[3], x[3];
  Projected(a, axis, pa);
  Projected(b, axis, pb);
  Projected(c, axis, pc);
  Projected(d, axis, pd);
  CrossProduct(pa, pb, ab);
  CrossProduct(pc, pd, cd);
  CrossProduct(ab, cd, x);
  const Big na = Unbounded(plane.n[axis]);
  Big h[4];
  h[u] = x[0] * na;
  h[v] = x[1] * na;
  h[axis] =
    -(Unbounded(plane.n[u]) * x[0] + Unbounded(plane.n[v]) * x[1] + Unbounded(plane.d) * x[2]);
  h[3] = x[2] * na;
  return RoundedHomogeneous(h);
}
}
