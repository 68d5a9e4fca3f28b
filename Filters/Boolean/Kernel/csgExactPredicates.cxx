// SPDX-License-Identifier: BSD-3-Clause
#include "csgExactPredicates.h"
#include "csgHomogeneous.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace csg
{
namespace
{
/**
 * A value computed in doubles from exact integers, with what bounds its rounding error:
 * `m` is the same expression over the magnitudes of the inputs with every difference a
 * sum, `k` the rounding steps along its deepest path. Then |v - exact| <= gamma_k m /
 * (1 - gamma_k), gamma_k = k u / (1 - k u), u = 2^-53 (Higham, Accuracy and Stability of
 * Numerical Algorithms, 3.1), which 2 k u m exceeds for any k used here.
 */
struct Approx
{
  double v = 0, m = 0;
  int k = 0;
};
Approx operator+(const Approx& a, const Approx& b)
{
  return { a.v + b.v, a.m + b.m, std::max(a.k, b.k) + 1 };
}
Approx operator-(const Approx& a, const Approx& b)
{
  return { a.v - b.v, a.m + b.m, std::max(a.k, b.k) + 1 };
}
Approx operator*(const Approx& a, const Approx& b)
{
  return { a.v * b.v, a.m * b.m, a.k + b.k + 1 };
}

/** A plane coefficient rounded once (IntPlane::Rounded). */
Approx Rounded(double v)
{
  return { v, std::fabs(v), 1 };
}

/** A grid coordinate: exact. */
Approx Exact(int64_t x)
{
  const double v = static_cast<double>(x);
  return { v, std::fabs(v), 0 };
}

/** plane(p), filtered. */
Approx Evaluate(const IntPlane& plane, const GridPoint& p)
{
  return Rounded(plane.Rounded[0]) * Exact(p.x[0]) + Rounded(plane.Rounded[1]) * Exact(p.x[1]) +
    Rounded(plane.Rounded[2]) * Exact(p.x[2]) + Rounded(plane.Rounded[3]);
}

/** The sign of `a` when its error bound allows, else 2. Overflow and NaN give 2 too. */
int FilteredSign(const Approx& a)
{
  const double bound = a.m * (2.0 * a.k * 0x1p-53);
  return a.v > bound ? 1 : a.v < -bound ? -1 : 2;
}

thread_local PredicateCounts counts;

/** Laplace's expansion along the first two rows, from 2 x 2 minors. */
template <class T>
T Det4(const T (&r)[4][4])
{
  auto top = [&](int i, int j) { return r[0][i] * r[1][j] - r[0][j] * r[1][i]; };
  auto bottom = [&](int i, int j) { return r[2][i] * r[3][j] - r[2][j] * r[3][i]; };
  return top(0, 1) * bottom(2, 3) - top(0, 2) * bottom(1, 3) + top(0, 3) * bottom(1, 2) +
    top(1, 2) * bottom(0, 3) - top(1, 3) * bottom(0, 2) + top(2, 3) * bottom(0, 1);
}

/** The rows (n, d) of the planes a, b, c, plane: det4 / det3(normals of a, b, c) is the
 * side value of the point where a, b and c meet. */
void PlaneRows(const IntPlane* const (&planes)[4], Int512 (&rows)[4][4])
{
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      rows[i][j] = Wide(planes[i]->n[j]);
    }
    rows[i][3] = Wide(planes[i]->d);
  }
}

void PlaneRows(const IntPlane* const (&planes)[4], Approx (&rows)[4][4])
{
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      rows[i][j] = Rounded(planes[i]->Rounded[j]);
    }
  }
}

template <class T>
T NormalsDet3(const T (&rows)[4][4], int skip)
{
  T m[3][3];
  for (int i = 0, r = 0; i < 4; ++i)
  {
    if (i != skip)
    {
      std::copy(rows[i], rows[i] + 3, m[r++]);
    }
  }
  return Det3(m);
}

/** The inputs among `meshes` that move, lowest (largest epsilon) first. */
std::vector<int> MovingMeshes(std::initializer_list<int> meshes)
{
  std::vector<int> moving;
  for (int m : meshes)
  {
    if (m >= 0)
    {
      moving.push_back(m);
    }
  }
  std::sort(moving.begin(), moving.end());
  moving.erase(std::unique(moving.begin(), moving.end()), moving.end());
  return moving;
}

Int128 DotDifference(const IntPlane& plane, const GridPoint& a, const GridPoint& b)
{
  Int128 sum = 0;
  for (int i = 0; i < 3; ++i)
  {
    sum += plane.n[i] * (static_cast<Int128>(a.x[i]) - b.x[i]);
  }
  return sum;
}
}

namespace
{
/**
 * The homogeneous coordinates (x, y, z, w) of a vertex in the number type T, from its planes'
 * coefficients (`coefficient(plane, j)`, j = 3 the offset) and grid coordinates.
 */
template <class T, class Coefficient, class Coordinate>
void Homogeneous(const ImplicitPoint& x, T (&h)[4], Coefficient coefficient, Coordinate coordinate)
{
  if (x.Order <= 1)
  {
    for (int i = 0; i < 3; ++i)
    {
      h[i] = coordinate(x.P.x[i]);
    }
    h[3] = coordinate(1);
    return;
  }
  const IntPlane* const* planes = x.Planes;
  if (x.Order == 2)
  {
    // p + t (q - p), t = E(p) / (E(p) - E(q)): (E(q) p - E(p) q, E(q) - E(p)).
    auto evaluate = [&](const GridPoint& p) {
      T sum = coefficient(*planes[0], 3);
      for (int i = 0; i < 3; ++i)
      {
        sum = sum + coefficient(*planes[0], i) * coordinate(p.x[i]);
      }
      return sum;
    };
    const T ep = evaluate(x.P), eq = evaluate(x.Q);
    for (int i = 0; i < 3; ++i)
    {
      h[i] = eq * coordinate(x.P.x[i]) - ep * coordinate(x.Q.x[i]);
    }
    h[3] = eq - ep;
    return;
  }
  // Cramer's rule: -(d_a (n_b x n_c) + d_b (n_c x n_a) + d_c (n_a x n_b)), det(n_a, n_b, n_c).
  T n[3][3], d[3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      n[i][j] = coefficient(*planes[i], j);
    }
    d[i] = coefficient(*planes[i], 3);
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    T sum = coordinate(0);
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      sum = sum - d[i] * (n[j][u] * n[k][w] - n[j][w] * n[k][u]);
    }
    h[axis] = sum;
  }
  h[3] = Det3(n);
}
}

Int512 Wide(Int128 x)
{
  const bool negative = x < 0;
  const unsigned __int128 magnitude =
    negative ? -static_cast<unsigned __int128>(x) : static_cast<unsigned __int128>(x);
  Int512 wide = static_cast<uint64_t>(magnitude >> 64);
  wide <<= 64;
  wide += static_cast<uint64_t>(magnitude);
  return negative ? Int512(-wide) : wide;
}

void ExactHomogeneous(const ImplicitPoint& x, Int512 (&h)[4])
{
  Homogeneous(
    x, h, [](const IntPlane& p, int j) { return Wide(j < 3 ? p.n[j] : p.d); },
    [](int64_t v) { return Int512(v); });
}

PredicateCounts& ThreadPredicateCounts()
{
  return counts;
}

// The vertex is p + t (q - p) with t = E(p) / (E(p) - E(q)), so
// plane(vertex) = (E(q) P(p) - E(p) P(q)) / (E(q) - E(p)).
int Side(const IntPlane& plane, const GridPoint& p, const GridPoint& q, const IntPlane& cut)
{
  const int denominator = Sign(DotDifference(cut, q, p));
  const int filtered =
    FilteredSign(Evaluate(cut, q) * Evaluate(plane, p) - Evaluate(cut, p) * Evaluate(plane, q));
  if (filtered != 2)
  {
    ++counts.Filtered;
    return filtered * denominator;
  }
  ++counts.Exact;
  const Int128 ep = cut.Eval(p), eq = cut.Eval(q), pp = plane.Eval(p), pq = plane.Eval(q);
  return Sign(Wide(eq) * Wide(pp) - Wide(ep) * Wide(pq)) * denominator;
}

int PerturbedSide(const IntPlane& plane, const GridPoint& p, const GridPoint& q, int segmentMesh,
  const IntPlane& cut)
{
  const int side = Side(plane, p, q, cut);
  if (side != 0)
  {
    return side;
  }
  // The numerator gains alpha (P(p) - P(q)) + beta (E(q) - E(p)), alpha = n_E.(t_seg - t_cut),
  // beta = n_P.(t_seg - t_plane); the denominator does not move.
  const Int128 planeDrop = DotDifference(plane, p, q), cutRise = DotDifference(cut, q, p);
  for (int m : MovingMeshes({ segmentMesh, cut.Mesh, plane.Mesh }))
  {
    const int alpha = (m == segmentMesh) - (m == cut.Mesh);
    const int beta = (m == segmentMesh) - (m == plane.Mesh);
    for (int c = 0; c < 3; ++c)
    {
      const Int512 coefficient =
        alpha * Wide(cut.n[c]) * Wide(planeDrop) + beta * Wide(plane.n[c]) * Wide(cutRise);
      if (coefficient != 0)
      {
        return Sign(coefficient) * Sign(cutRise);
      }
    }
  }
  return 0;
}

int Side(const IntPlane& plane, const IntPlane& a, const IntPlane& b, const IntPlane& c)
{
  const IntPlane* const planes[4] = { &a, &b, &c, &plane };
  Approx rows[4][4];
  PlaneRows(planes, rows);
  const int d4 = FilteredSign(Det4(rows)), d3 = FilteredSign(NormalsDet3(rows, 3));
  if (d4 != 2 && d3 != 2)
  {
    ++counts.Filtered;
    return d4 * d3;
  }
  ++counts.Exact;
  Int512 exact[4][4];
  PlaneRows(planes, exact);
  return Sign(Det4(exact)) * Sign(NormalsDet3(exact, 3));
}

int PerturbedSide(const IntPlane& plane, const IntPlane& a, const IntPlane& b, const IntPlane& c)
{
  const int side = Side(plane, a, b, c);
  if (side != 0)
  {
    return side;
  }
  // Row i's offset becomes d_i - eps_mi (n_i . v), and the determinant is linear in the
  // offsets' column: it gains -sum_i eps_mi (n_i . v) C_i, C_i the offset's cofactor.
  const IntPlane* const planes[4] = { &a, &b, &c, &plane };
  Int512 rows[4][4], cofactor[4];
  PlaneRows(planes, rows);
  for (int i = 0; i < 4; ++i)
  {
    cofactor[i] = (i % 2 == 1 ? 1 : -1) * NormalsDet3(rows, i); // (-1)^(i+3)
  }
  const int orientation = Sign(NormalsDet3(rows, 3));
  for (int m : MovingMeshes({ a.Mesh, b.Mesh, c.Mesh, plane.Mesh }))
  {
    for (int k = 0; k < 3; ++k)
    {
      Int512 coefficient = 0;
      for (int i = 0; i < 4; ++i)
      {
        if (planes[i]->Mesh == m)
        {
          coefficient -= rows[i][k] * cofactor[i];
        }
      }
      if (coefficient != 0)
      {
        return Sign(coefficient) * orientation;
      }
    }
  }
  return 0;
}

int TripleSign(const IntPlane& a, const IntPlane& b, const IntPlane& c)
{
  const IntPlane* const planes[3] = { &a, &b, &c };
  Approx rows[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      rows[i][j] = Rounded(planes[i]->Rounded[j]);
    }
  }
  const int sign = FilteredSign(Det3(rows));
  if (sign != 2)
  {
    return sign;
  }
  Int512 exact[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      exact[i][j] = Wide(planes[i]->n[j]);
    }
  }
  return Sign(Det3(exact));
}

bool MeetInPoint(const IntPlane& a, const IntPlane& b, const IntPlane& c)
{
  return TripleSign(a, b, c) != 0;
}

void Prepare(ImplicitPoint& x)
{
  Approx h[4];
  Homogeneous(
    x, h, [](const IntPlane& p, int j) { return Rounded(p.Rounded[j]); },
    [](int64_t v) { return Exact(v); }); // a lambda, not a function pointer: inlined
  x.Rounding = 0;
  for (int i = 0; i < 4; ++i)
  {
    x.H[i] = h[i].v;
    x.Magnitude[i] = h[i].m;
    x.Rounding = std::max(x.Rounding, h[i].k);
  }
  x.Prepared = true;
}

int PerturbedSide(const IntPlane& plane, const ImplicitPoint& x)
{
  if (x.Prepared && x.Order >= 2)
  {
    Approx side = Rounded(plane.Rounded[3]) * Approx{ x.H[3], x.Magnitude[3], x.Rounding };
    for (int i = 0; i < 3; ++i)
    {
      side = side + Rounded(plane.Rounded[i]) * Approx{ x.H[i], x.Magnitude[i], x.Rounding };
    }
    const int s = FilteredSign(side),
              w = FilteredSign(Approx{ x.H[3], x.Magnitude[3], x.Rounding });
    if (s != 2 && w != 2)
    {
      ++counts.Filtered;
      return s * w;
    }
  }
  switch (x.Order)
  {
    case 0:
    case 1:
      return PerturbedSide(plane, x.P, x.Order == 0 ? -1 : x.Mesh);
    case 2:
      return PerturbedSide(plane, x.P, x.Q, x.Mesh, *x.Planes[0]);
    default:
      return PerturbedSide(plane, *x.Planes[0], *x.Planes[1], *x.Planes[2]);
  }
}

Vec3 ApproximatePosition(const ImplicitPoint& x)
{
  if (x.Prepared)
  {
    // |x_i - H_i / w| <= (e_i + |H_i / w| e_w) / (|w| - e_w), e the error bounds.
    const double w = x.H[3], ew = x.Magnitude[3] * (2.0 * x.Rounding * 0x1p-53);
    if (std::fabs(w) > 2 * ew)
    {
      Vec3 position;
      bool close = true;
      for (int i = 0; i < 3; ++i)
      {
        position[i] = x.H[i] / w;
        const double error = x.Magnitude[i] * (2.0 * x.Rounding * 0x1p-53);
        close = close && (error + std::fabs(position[i]) * ew) / (std::fabs(w) - ew) < 0.125;
      }
      if (close)
      {
        return position;
      }
    }
  }
  SnapGrid steps; // exponent 0, origin 0: positions in grid steps
  switch (x.Order)
  {
    case 0:
    case 1:
      return steps.ToWorld(x.P);
    case 2:
      return Position(steps, x.P, x.Q, *x.Planes[0]);
    default:
      return Position(steps, *x.Planes[0], *x.Planes[1], *x.Planes[2]);
  }
}

bool CertainlyOutside(const ImplicitPoint& x, const Box& box)
{
  const double w = x.H[3], ew = x.Magnitude[3] * (2.0 * x.Rounding * 0x1p-53);
  if (!x.Prepared || !(std::fabs(w) > 2 * ew))
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    // As in ApproximatePosition, and the division's own rounding.
    const double position = x.H[i] / w;
    const double error =
      (x.Magnitude[i] * (2.0 * x.Rounding * 0x1p-53) + std::fabs(position) * ew) /
        (std::fabs(w) - ew) +
      std::fabs(position) * 0x1p-52;
    if (position + error < box.lo[i] || position - error > box.hi[i])
    {
      return true;
    }
  }
  return false;
}

int PerturbedAxisEdgeSide(const GridPoint& a, const GridPoint& b, int axis, int mesh,
  const ImplicitPoint& x, const Vec3& approximate)
{
  // The plane's value is t2 (x1 - a1) - t1 (x2 - a2), t = b - a exact in doubles; the
  // approximate position moves it by at most (|t1| + |t2|) / 8, the doubles by 3 roundings of
  // the magnitudes (Higham's gamma_3, widened).
  const int k1 = (axis + 1) % 3, k2 = (axis + 2) % 3;
  const double t1 = static_cast<double>(b.x[k1] - a.x[k1]),
               t2 = static_cast<double>(b.x[k2] - a.x[k2]);
  const double u1 = t2 * (approximate[k1] - static_cast<double>(a.x[k1])),
               u2 = t1 * (approximate[k2] - static_cast<double>(a.x[k2]));
  const double value = u1 - u2;
  const double bound =
    (std::fabs(t1) + std::fabs(t2)) * (0.125 + 0x1p-50) + (std::fabs(u1) + std::fabs(u2)) * 0x1p-50;
  if (value > bound || value < -bound)
  {
    ++counts.Filtered;
    return value > 0 ? 1 : -1;
  }
  return PerturbedSide(AxisEdgePlane(a, b, axis, mesh), x);
}

Vec3 RoundedPosition(const ImplicitPoint& x)
{
  if (x.Order <= 1)
  {
    return Vec3(
      static_cast<double>(x.P.x[0]), static_cast<double>(x.P.x[1]), static_cast<double>(x.P.x[2]));
  }
  const double scale = std::ldexp(1.0, PositionFractionBits);
  // The filter, in a frame whose origin o is the grid point nearest the vertex: the planes'
  // offsets there are exact in 128 bits and small, so the coordinates relative to o, within
  // a step, come out to well under 2^-PositionFractionBits, which at o's magnitude (up to
  // 2^GridBits) no double could resolve.
  const Vec3 approximate = ApproximatePosition(x);
  ImplicitPoint local = x;
  GridPoint o;
  bool decided = true;
  for (int i = 0; i < 3; ++i)
  {
    decided = decided && std::fabs(approximate[i]) < 0x1p41;
    o.x[i] = decided ? std::llround(approximate[i]) : 0;
    local.P.x[i] -= o.x[i];
    local.Q.x[i] -= o.x[i];
  }
  Approx filtered[4];
  Homogeneous(
    local, filtered,
    [&](const IntPlane& p, int j) {
      return Rounded(j < 3 ? p.Rounded[j] : IntPlane::ToDouble(p.Eval(o)));
    },
    [](int64_t v) { return Exact(v); });
  const double w = filtered[3].v, ew = filtered[3].m * (2.0 * filtered[3].k * 0x1p-53);
  decided = decided && std::fabs(w) > 2 * ew;
  Vec3 rounded;
  for (int i = 0; i < 3 && decided; ++i)
  {
    // The scaled coordinate and its error bound: certain when no half-way point lies within.
    const double value = filtered[i].v / w * scale;
    const double error = scale *
        (filtered[i].m * (2.0 * filtered[i].k * 0x1p-53) + std::fabs(filtered[i].v / w) * ew) /
        (std::fabs(w) - ew) +
      std::fabs(value) * 0x1p-50; // the division's and the scaling's own rounding, widely
    const double nearest = std::nearbyint(value);
    decided = std::fabs(std::fabs(value - nearest) - 0.5) > error;
    // Both terms are integers below 2^53: the sum is exact.
    rounded[i] = (static_cast<double>(o.x[i]) * scale + nearest) / scale;
  }
  if (decided)
  {
    return rounded;
  }
  // Exactly, with integer division.
  Int512 h[4];
  ExactHomogeneous(x, h);
  return RoundedHomogeneous(h);
}

Vec3 Position(const SnapGrid& grid, const GridPoint& p, const GridPoint& q, const IntPlane& cut)
{
  const Int128 ep = cut.Eval(p);
  const double t = static_cast<double>(ep) / static_cast<double>(ep - cut.Eval(q));
  double x[3];
  for (int i = 0; i < 3; ++i)
  {
    x[i] = static_cast<double>(p.x[i]) + t * static_cast<double>(q.x[i] - p.x[i]);
  }
  return grid.ToWorld(x, 1.0);
}

Vec3 Position(const SnapGrid& grid, const IntPlane& a, const IntPlane& b, const IntPlane& c)
{
  ImplicitPoint x;
  x.Order = 3;
  x.Planes[0] = &a;
  x.Planes[1] = &b;
  x.Planes[2] = &c;
  Int512 h[4];
  ExactHomogeneous(x, h);
  const double numerator[3] = { h[0].convert_to<double>(), h[1].convert_to<double>(),
    h[2].convert_to<double>() };
  return grid.ToWorld(numerator, h[3].convert_to<double>());
}
}
