// SPDX-License-Identifier: BSD-3-Clause
// The exact predicates against GMP's rationals, which build every plane and vertex from the
// grid points on their own: random configurations on the full grid and on a tiny one (where
// points on planes are frequent), configurations built to be degenerate, the symbolic
// perturbation against concrete translations small enough to stand for it, the edge-plane
// point-in-facet test against barycentric signs, and the exact polygon classification.
#include "csgExactPredicates.h"

#include "csgTestCheck.h"

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace
{
using csg::GridPoint;
using csg::IntPlane;
using Q = mpq_class;

struct QPoint
{
  Q x[3];
};
struct QPlane
{
  Q n[3], d;
  Q Eval(const QPoint& p) const { return n[0] * p.x[0] + n[1] * p.x[1] + n[2] * p.x[2] + d; }
};

int QSign(const Q& v)
{
  return sgn(v);
}

/** A facet of the test: the plane through three grid points of input `mesh`. */
struct Facet
{
  GridPoint a, b, c;
  int mesh;
  IntPlane plane;
};

/** Concrete stand-ins for the perturbation's infinitesimals, each step far beyond the
 * coefficients' 2^420. A negative mesh stays put. */
QPoint Translation(int mesh, bool perturbed)
{
  QPoint t;
  if (perturbed && mesh >= 0)
  {
    mpq_class epsilon(1), delta(1);
    mpq_div_2exp(epsilon.get_mpq_t(), epsilon.get_mpq_t(), 1500 * (mesh + 1));
    mpq_div_2exp(delta.get_mpq_t(), delta.get_mpq_t(), 500);
    t.x[0] = epsilon;
    t.x[1] = epsilon * delta;
    t.x[2] = epsilon * delta * delta;
  }
  return t;
}

QPoint Lift(const GridPoint& p, int mesh, bool perturbed)
{
  const QPoint t = Translation(mesh, perturbed);
  QPoint q;
  for (int i = 0; i < 3; ++i)
  {
    q.x[i] = Q(static_cast<long>(p.x[i])) + t.x[i];
  }
  return q;
}

QPlane Through(const Facet& f, bool perturbed)
{
  const QPoint a = Lift(f.a, f.mesh, perturbed), b = Lift(f.b, f.mesh, perturbed),
               c = Lift(f.c, f.mesh, perturbed);
  Q u[3], v[3];
  for (int i = 0; i < 3; ++i)
  {
    u[i] = b.x[i] - a.x[i];
    v[i] = c.x[i] - a.x[i];
  }
  QPlane p;
  p.n[0] = u[1] * v[2] - u[2] * v[1];
  p.n[1] = u[2] * v[0] - u[0] * v[2];
  p.n[2] = u[0] * v[1] - u[1] * v[0];
  p.d = -(p.n[0] * a.x[0] + p.n[1] * a.x[1] + p.n[2] * a.x[2]);
  return p;
}

QPoint Crossing(const QPoint& p, const QPoint& q, const QPlane& cut)
{
  const Q t = cut.Eval(p) / (cut.Eval(p) - cut.Eval(q));
  QPoint x;
  for (int i = 0; i < 3; ++i)
  {
    x.x[i] = p.x[i] + t * (q.x[i] - p.x[i]);
  }
  return x;
}

Q Det3(const Q (&m)[3][3])
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/** Cramer's rule over the rationals. */
QPoint Meet(const QPlane& a, const QPlane& b, const QPlane& c)
{
  const QPlane* planes[3] = { &a, &b, &c };
  Q m[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m[i][j] = planes[i]->n[j];
    }
  }
  const Q det = Det3(m);
  QPoint x;
  for (int axis = 0; axis < 3; ++axis)
  {
    Q column[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        column[i][j] = j == axis ? Q(-planes[i]->d) : m[i][j];
      }
    }
    x.x[axis] = Det3(column) / det;
  }
  return x;
}

class Random
{
public:
  explicit Random(uint64_t seed)
    : Engine(seed)
  {
  }
  /** Uniform in [-range, range] (plain modulo: the same numbers on every standard library). */
  int64_t Next(int64_t range)
  {
    return static_cast<int64_t>(this->Engine() % (2 * range + 1)) - range;
  }
  GridPoint Point(int64_t range)
  {
    GridPoint p;
    for (int64_t& x : p.x)
    {
      x = this->Next(range);
    }
    return p;
  }
  Facet MakeFacet(int64_t range, int mesh)
  {
    Facet f{ this->Point(range), this->Point(range), this->Point(range), mesh, {} };
    f.plane = csg::PlaneThrough(f.a, f.b, f.c, mesh);
    return f;
  }

private:
  std::mt19937_64 Engine;
};

IntPlane Flipped(IntPlane p)
{
  for (auto& n : p.n)
  {
    n = -n;
  }
  p.d = -p.d;
  p.Round();
  return p;
}

/** Random order-1, 2 and 3 side tests within `range` of the origin, four inputs. */
void CheckRandom(Random& random, int64_t range, int cases, int& zeros)
{
  for (int n = 0; n < cases; ++n)
  {
    const Facet p = random.MakeFacet(range, 3), e = random.MakeFacet(range, 1);
    const Facet a = random.MakeFacet(range, 0), b = random.MakeFacet(range, 1),
                c = random.MakeFacet(range, 2);
    const GridPoint s = random.Point(range), t = random.Point(range);
    if (p.plane.Degenerate() || e.plane.Degenerate() || a.plane.Degenerate() ||
      b.plane.Degenerate() || c.plane.Degenerate())
    {
      continue;
    }
    for (bool perturbed : { false, true })
    {
      const QPlane qp = Through(p, perturbed);
      // Order 1: the point s of input 2.
      const int side1 = perturbed ? csg::PerturbedSide(p.plane, s, 2) : csg::Side(p.plane, s);
      CSG_CHECK(side1 == QSign(qp.Eval(Lift(s, 2, perturbed))), "order 1, range %lld case %d",
        (long long)range, n);
      // Order 2: the segment s -> t of input 0 through e.
      if (csg::Sign(e.plane.Eval(s)) * csg::Sign(e.plane.Eval(t)) < 0)
      {
        const int side2 = perturbed ? csg::PerturbedSide(p.plane, s, t, 0, e.plane)
                                    : csg::Side(p.plane, s, t, e.plane);
        const QPoint x =
          Crossing(Lift(s, 0, perturbed), Lift(t, 0, perturbed), Through(e, perturbed));
        CSG_CHECK(side2 == QSign(qp.Eval(x)), "order 2, range %lld case %d", (long long)range, n);
        zeros += side2 == 0;
      }
      // Order 3: a, b and c of inputs 0, 1 and 2.
      if (csg::MeetInPoint(a.plane, b.plane, c.plane))
      {
        const int side3 = perturbed ? csg::PerturbedSide(p.plane, a.plane, b.plane, c.plane)
                                    : csg::Side(p.plane, a.plane, b.plane, c.plane);
        const QPoint x = Meet(Through(a, perturbed), Through(b, perturbed), Through(c, perturbed));
        CSG_CHECK(side3 == QSign(qp.Eval(x)), "order 3, range %lld case %d", (long long)range, n);
        zeros += side3 == 0;
      }
    }
  }
}

/** Vertices exactly on the tested plane: all four planes through one grid point, or the
 * segment's crossing at a grid point; perturbed, each is decided, like concrete motion. */
void CheckDegenerate(Random& random, int64_t range, int cases)
{
  for (int n = 0; n < cases; ++n)
  {
    const GridPoint x = random.Point(range);
    auto facetThrough = [&](int mesh) {
      Facet f{ x, random.Point(range), random.Point(range), mesh, {} };
      f.plane = csg::PlaneThrough(f.a, f.b, f.c, mesh);
      return f;
    };
    const int planeMesh = static_cast<int>(n % 4) == 3 ? -1 : 3;
    Facet p = facetThrough(planeMesh);
    const Facet a = facetThrough(0), b = facetThrough(1), c = facetThrough(2);
    if (p.plane.Degenerate() || !csg::MeetInPoint(a.plane, b.plane, c.plane))
    {
      continue;
    }
    CSG_CHECK(
      csg::Side(p.plane, a.plane, b.plane, c.plane) == 0, "order 3 through one point, case %d", n);
    const int perturbed = csg::PerturbedSide(p.plane, a.plane, b.plane, c.plane);
    const QPoint moved = Meet(Through(a, true), Through(b, true), Through(c, true));
    CSG_CHECK(perturbed != 0 && perturbed == QSign(Through(p, true).Eval(moved)),
      "order 3 perturbed, case %d: %d", n, perturbed);
    CSG_CHECK(csg::PerturbedSide(Flipped(p.plane), a.plane, b.plane, c.plane) == -perturbed,
      "order 3 perturbed, flipped plane, case %d", n);

    // A segment of input 1 through x crossing a's plane there, against p.
    GridPoint s = random.Point(range), t;
    for (int i = 0; i < 3; ++i)
    {
      t.x[i] = 2 * x.x[i] - s.x[i];
    }
    if (csg::Sign(a.plane.Eval(s)) * csg::Sign(a.plane.Eval(t)) < 0)
    {
      CSG_CHECK(csg::Side(p.plane, s, t, a.plane) == 0, "order 2 through a grid point, case %d", n);
      const int side = csg::PerturbedSide(p.plane, s, t, 1, a.plane);
      const QPoint y = Crossing(Lift(s, 1, true), Lift(t, 1, true), Through(a, true));
      CSG_CHECK(side != 0 && side == QSign(Through(p, true).Eval(y)),
        "order 2 perturbed, case %d: %d", n, side);
    }
    const int side1 = csg::PerturbedSide(p.plane, x, 1);
    CSG_CHECK(side1 != 0 && side1 == QSign(Through(p, true).Eval(Lift(x, 1, true))),
      "order 1 perturbed, case %d", n);
  }
}

/** The order-2 vertex of a segment through a triangle, inside by edge planes against its
 * barycentric signs (the signs of the sub-triangles' normals along the triangle's). */
void CheckEdgePlanes(Random& random, int64_t range, int cases)
{
  for (int n = 0; n < cases; ++n)
  {
    const Facet f = random.MakeFacet(range, 0);
    const GridPoint s = random.Point(range), t = random.Point(range);
    if (f.plane.Degenerate() || csg::Sign(f.plane.Eval(s)) * csg::Sign(f.plane.Eval(t)) >= 0)
    {
      continue;
    }
    const GridPoint corners[3] = { f.a, f.b, f.c };
    const QPoint q[3] = { Lift(f.a, 0, false), Lift(f.b, 0, false), Lift(f.c, 0, false) };
    const QPlane plane = Through(f, false);
    const QPoint x = Crossing(Lift(s, 1, false), Lift(t, 1, false), plane);
    for (int k = 0; k < 3; ++k)
    {
      const IntPlane edge = csg::EdgePlane(corners[k], corners[(k + 1) % 3], f.plane);
      const QPoint& u = q[k];
      const QPoint& v = q[(k + 1) % 3];
      Q e[3], w[3];
      for (int i = 0; i < 3; ++i)
      {
        e[i] = v.x[i] - u.x[i];
        w[i] = x.x[i] - u.x[i];
      }
      // (e x w) . n > 0: x is to the left of the edge, inside.
      const Q left = (e[1] * w[2] - e[2] * w[1]) * plane.n[0] +
        (e[2] * w[0] - e[0] * w[2]) * plane.n[1] + (e[0] * w[1] - e[1] * w[0]) * plane.n[2];
      CSG_CHECK(csg::Side(edge, s, t, f.plane) == -QSign(left), "edge plane %d, case %d", k, n);
    }
  }
}

/** floor(v 2^PositionFractionBits + 1/2): the rounding RoundedPosition promises. */
mpz_class RoundedSteps(const Q& v)
{
  Q scaled = v;
  mpq_mul_2exp(scaled.get_mpq_t(), scaled.get_mpq_t(), csg::PositionFractionBits);
  scaled += Q(1, 2);
  mpz_class floor;
  mpz_fdiv_q(floor.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  return floor;
}

/** The positions of an implicit point against its rational one `exact`: the rounding, the
 * approximation, the box rejection and the filtered edge-plane sides. */
void CheckPosition(Random& random, const csg::ImplicitPoint& x, const QPoint& exact, int64_t range,
  const char* what, int n)
{
  const csg::Vec3 rounded = csg::RoundedPosition(x), approximate = csg::ApproximatePosition(x);
  for (int i = 0; i < 3; ++i)
  {
    const mpz_class steps(std::ldexp(rounded[i], csg::PositionFractionBits));
    CSG_CHECK(steps == RoundedSteps(exact.x[i]), "%s rounded, case %d axis %d", what, n, i);
    CSG_CHECK(abs(Q(approximate[i]) - exact.x[i]) < Q(1, 8), "%s approximate, case %d", what, n);
  }
  // A box around the rounded position, moved a little off it along one axis.
  csg::Box box;
  const int axis = n % 3;
  const double offset = static_cast<double>(random.Next(4)) / 2;
  for (int i = 0; i < 3; ++i)
  {
    box.lo[i] = std::floor(rounded[i]) + (i == axis ? offset : -1);
    box.hi[i] = box.lo[i] + 1 + (i == axis ? 0 : 1);
  }
  if (csg::CertainlyOutside(x, box))
  {
    bool outside = false;
    for (int i = 0; i < 3; ++i)
    {
      outside = outside || exact.x[i] < Q(box.lo[i]) || exact.x[i] > Q(box.hi[i]);
    }
    CSG_CHECK(outside, "%s certainly outside, case %d", what, n);
  }
  // Edges far away, near and through the grid point nearest the vertex.
  GridPoint nearest;
  for (int i = 0; i < 3; ++i)
  {
    nearest.x[i] = std::llround(rounded[i]);
  }
  for (int kind = 0; kind < 3; ++kind)
  {
    GridPoint a = kind == 0 ? random.Point(range) : nearest, b = random.Point(range);
    if (kind == 1)
    {
      a.x[(axis + 1) % 3] += random.Next(1);
    }
    const int edgeAxis = static_cast<int>(random.Next(1) + 1);
    const csg::IntPlane plane = csg::AxisEdgePlane(a, b, edgeAxis, 3);
    if (!plane.Degenerate())
    {
      CSG_CHECK(csg::PerturbedAxisEdgeSide(a, b, edgeAxis, 3, x, approximate) ==
          csg::PerturbedSide(plane, x),
        "%s axis-edge side %d, case %d", what, kind, n);
    }
  }
}

/** Order-2 and order-3 vertices at random, and crossings exactly half-way between two
 * output positions (where only the exact rounding decides). */
void CheckPositions(Random& random, int64_t range, int cases)
{
  for (int n = 0; n < cases; ++n)
  {
    const Facet e = random.MakeFacet(range, 1), a = random.MakeFacet(range, 0),
                b = random.MakeFacet(range, 1), c = random.MakeFacet(range, 2);
    const GridPoint s = random.Point(range), t = random.Point(range);
    if (!e.plane.Degenerate() && csg::Sign(e.plane.Eval(s)) * csg::Sign(e.plane.Eval(t)) < 0)
    {
      csg::ImplicitPoint x;
      x.Order = 2;
      x.Mesh = 0;
      x.P = s;
      x.Q = t;
      x.Planes[0] = &e.plane;
      csg::Prepare(x);
      CheckPosition(random, x, Crossing(Lift(s, 0, false), Lift(t, 0, false), Through(e, false)),
        range, "order 2", n);
    }
    if (!a.plane.Degenerate() && !b.plane.Degenerate() && !c.plane.Degenerate() &&
      csg::MeetInPoint(a.plane, b.plane, c.plane))
    {
      csg::ImplicitPoint x;
      x.Order = 3;
      x.Planes[0] = &a.plane;
      x.Planes[1] = &b.plane;
      x.Planes[2] = &c.plane;
      csg::Prepare(x);
      const QPoint exact = Meet(Through(a, false), Through(b, false), Through(c, false));
      bool inRange = true;
      for (const Q& coordinate : exact.x)
      {
        inRange = inRange && abs(coordinate) < Q(static_cast<long>(range));
      }
      if (inRange) // positions are rounded for vertices within the inputs' box only
      {
        CheckPosition(random, x, exact, range, "order 3", n);
      }
    }
  }
  // The planes 8192 x + y -+ 1 = 0 (through (0, +-1, 0)) meet the x axis at +-2^-13, half-way
  // between two output positions: rounded half up, to 2^-12 and 0.
  for (int sign : { 1, -1 })
  {
    const Facet half{ GridPoint{ { 0, sign, 0 } }, GridPoint{ { 0, sign, 1 } },
      GridPoint{ { 1, sign - 8192, 0 } }, 1, {} };
    const IntPlane plane = csg::PlaneThrough(half.a, half.b, half.c, 1);
    csg::ImplicitPoint x;
    x.Order = 2;
    x.Mesh = 0;
    x.P = GridPoint{ { -1, 0, 0 } };
    x.Q = GridPoint{ { 1, 0, 0 } };
    x.Planes[0] = &plane;
    csg::Prepare(x);
    const csg::Vec3 rounded = csg::RoundedPosition(x);
    CSG_CHECK(rounded[0] == (sign > 0 ? std::ldexp(1.0, -csg::PositionFractionBits) : 0.0) &&
        rounded[1] == 0 && rounded[2] == 0,
      "half-way crossing %d rounded to %g", sign, rounded[0]);
  }
}

void CheckGrid()
{
  csg::Box box;
  box.Add(csg::Vec3(-1.5, 0.25, 3));
  box.Add(csg::Vec3(2.5, 1, 7));
  const csg::SnapGrid grid = csg::SnapGrid::Fit(box);
  for (const csg::Vec3& p : { box.lo, box.hi, csg::Vec3(0.125, 0.5, 5.75) })
  {
    const GridPoint q = grid.Snap(p);
    const csg::Vec3 back = grid.ToWorld(q);
    CSG_CHECK(back.x == p.x && back.y == p.y && back.z == p.z, "coarse points snap to themselves");
    for (int64_t x : q.x)
    {
      CSG_CHECK(x <= (int64_t(1) << csg::GridBits) && x >= -(int64_t(1) << csg::GridBits),
        "within the grid's bits");
    }
  }
  const csg::Vec3 odd(0.1, 1.0 / 3.0, 2 * std::acos(0.0));
  const csg::Vec3 snapped = grid.ToWorld(grid.Snap(odd));
  const double step = std::ldexp(1.0, -grid.GetExponent());
  CSG_CHECK(std::fabs(snapped.x - odd.x) <= 0.5 * step &&
      std::fabs(snapped.y - odd.y) <= 0.5 * step && std::fabs(snapped.z - odd.z) <= 0.5 * step,
    "a snap moves by half a step at most");
  CSG_CHECK(step <= 4.0 / std::ldexp(1.0, csg::GridBits - 2),
    "the step resolves the box to the grid's bits");

  // Far from the origin the step is the doubles' own: every double there snaps to itself.
  csg::Box far;
  far.Add(csg::Vec3(1e6, 1e6, 1e6));
  far.Add(csg::Vec3(1e6 + 1e-6, 1e6 + 1e-6, 1e6 + 1e-6));
  const csg::SnapGrid fine = csg::SnapGrid::Fit(far);
  const csg::Vec3 inside(std::nextafter(1e6, 2e6), 1e6 + 5e-7, std::nextafter(1e6 + 1e-6, 0.0));
  const csg::Vec3 kept = fine.ToWorld(fine.Snap(inside));
  CSG_CHECK(kept.x == inside.x && kept.y == inside.y && kept.z == inside.z,
    "doubles far out snap to themselves");

  // Order-3 positions round once, near the rational vertex.
  Random random(7);
  for (int n = 0; n < 200; ++n)
  {
    const Facet a = random.MakeFacet(1 << 20, 0), b = random.MakeFacet(1 << 20, 1),
                c = random.MakeFacet(1 << 20, 2);
    if (!csg::MeetInPoint(a.plane, b.plane, c.plane))
    {
      continue;
    }
    const QPoint x = Meet(Through(a, false), Through(b, false), Through(c, false));
    const csg::Vec3 origin = grid.ToWorld(GridPoint());
    const csg::Vec3 w = csg::Position(grid, a.plane, b.plane, c.plane);
    for (int i = 0; i < 3; ++i)
    {
      const double exact = origin[i] + x.x[i].get_d() * step;
      CSG_CHECK(
        std::fabs(w[i] - exact) <= 1e-12 * std::fabs(exact), "order-3 position, case %d", n);
    }
  }
}

mpz_class ToMpz(csg::Int128 v)
{
  const bool negative = v < 0;
  const unsigned __int128 m = negative ? -static_cast<unsigned __int128>(v) : v;
  mpz_class r(static_cast<unsigned long>(m >> 64));
  r <<= 64;
  r += static_cast<unsigned long>(static_cast<uint64_t>(m));
  return negative ? mpz_class(-r) : r;
}

/**
 * OrderAboutEdge against pseudo-angles in rationals: each facet's direction away from the
 * edge (n x axis, reversed for facets walking it backwards) in a frame about the axis, from
 * the first direction's, counter-clockwise. Random facets, and two directions within 2^-80
 * of each other near half a turn, which angles in doubles cannot tell apart.
 */
void CheckOrderAboutEdge(Random& random, int64_t range, int cases)
{
  auto reference = [](const GridPoint& a, const GridPoint& b, const std::vector<IntPlane>& planes,
                     const std::vector<uint8_t>& forward) {
    Q axis[3], e1[3], e2[3];
    for (int i = 0; i < 3; ++i)
    {
      axis[i] = Q(static_cast<long>(b.x[i] - a.x[i]));
    }
    auto cross = [](const Q* u, const Q* v, Q* w) {
      for (int i = 0; i < 3; ++i)
      {
        w[i] = u[(i + 1) % 3] * v[(i + 2) % 3] - u[(i + 2) % 3] * v[(i + 1) % 3];
      }
    };
    const Q ex[3] = { 1, 0, 0 }, ey[3] = { 0, 1, 0 };
    cross(axis, axis[1] == 0 && axis[2] == 0 ? ey : ex, e1);
    cross(axis, e1, e2);
    std::vector<Q> angle;
    for (size_t k = 0; k < planes.size(); ++k)
    {
      Q n[3], into[3];
      for (int i = 0; i < 3; ++i)
      {
        n[i] = Q(ToMpz(planes[k].n[i]));
      }
      cross(n, axis, into);
      Q x = 0, y = 0;
      for (int i = 0; i < 3; ++i)
      {
        x += into[i] * e1[i] * (forward[k] ? 1 : -1);
        y += into[i] * e2[i] * (forward[k] ? 1 : -1);
      }
      // A pseudo-angle in [0, 4), increasing counter-clockwise.
      const Q p = y / (abs(x) + abs(y));
      angle.push_back(x >= 0 ? (y >= 0 ? p : 4 + p) : 2 - p);
    }
    std::vector<Q> from(angle.size());
    for (size_t k = 0; k < angle.size(); ++k)
    {
      from[k] = angle[k] - angle[0] + (angle[k] < angle[0] ? 4 : 0);
    }
    std::vector<size_t> order(angle.size());
    for (size_t k = 0; k < order.size(); ++k)
    {
      order[k] = k;
    }
    std::stable_sort(
      order.begin(), order.end(), [&](size_t p, size_t q) { return from[p] < from[q]; });
    return order;
  };
  auto check = [&](const GridPoint& a, const GridPoint& b, const std::vector<IntPlane>& planes,
                 const std::vector<uint8_t>& forward, const char* what) {
    std::vector<const IntPlane*> pointers;
    for (const IntPlane& p : planes)
    {
      pointers.push_back(&p);
    }
    const bool same =
      csg::OrderAboutEdge(a, b, pointers, forward) == reference(a, b, planes, forward);
    CSG_CHECK(same, "order about an edge: %s", what);
    return same;
  };
  int agreed = 0;
  for (int c = 0; c < cases; ++c)
  {
    const GridPoint a = random.Point(range), b = random.Point(range);
    if (a.x[0] == b.x[0] && a.x[1] == b.x[1] && a.x[2] == b.x[2])
    {
      continue;
    }
    std::vector<IntPlane> planes;
    std::vector<uint8_t> forward;
    for (int k = 0; k < 6; ++k)
    {
      const IntPlane p = csg::PlaneThrough(a, b, random.Point(range), 0);
      if (!p.Degenerate())
      {
        planes.push_back(p);
        forward.push_back(static_cast<uint8_t>(random.Next(1) > 0));
      }
    }
    agreed += check(a, b, planes, forward, "random facets");
  }
  CSG_CHECK(agreed > cases / 2, "%d random edges ordered", agreed);
  // About z, directions (-2^40, 1) and (-(2^40 + 1), 1): n = (-dy, dx, 0) gives n x z = d.
  const int64_t big = int64_t(1) << 40;
  std::vector<IntPlane> planes(4);
  const int64_t directions[4][2] = { { 1, 0 }, { -big - 1, 1 }, { 0, -1 }, { -big, 1 } };
  for (int k = 0; k < 4; ++k)
  {
    planes[k].n[0] = -directions[k][1];
    planes[k].n[1] = directions[k][0];
  }
  GridPoint top;
  top.x[2] = 1;
  check(GridPoint(), top, planes, { 1, 1, 1, 1 }, "directions 2^-80 apart");
}

void CheckPolygons()
{
  auto shape = [](std::initializer_list<std::array<int64_t, 3>> corners) {
    std::vector<GridPoint> points;
    for (const auto& c : corners)
    {
      points.push_back(GridPoint{ { c[0], c[1], c[2] } });
    }
    return csg::ClassifyPolygon(points.data(), static_cast<int>(points.size()));
  };
  using S = csg::PolygonShape;
  CSG_CHECK(shape({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 0, 2, 0 } }) == S::Convex, "square");
  CSG_CHECK(shape({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 0, 2, 0 } }) == S::Convex,
    "straight corner");
  CSG_CHECK(
    shape({ { 0, 0, 0 }, { 0, 2, 0 }, { 2, 2, 0 }, { 2, 0, 0 } }) == S::Convex, "clockwise square");
  CSG_CHECK(shape({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 1, 2, 0 },
              { 0, 2, 0 } }) == S::PlanarNotConvex,
    "L");
  CSG_CHECK(
    shape({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 2, 1 }, { 0, 2, 0 } }) == S::NotPlanar, "bent quad");
  CSG_CHECK(shape({ { 0, 0, 0 }, { 1, 1, 1 }, { 3, 3, 3 } }) == S::ZeroArea, "collinear");
  CSG_CHECK(shape({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 } }) == S::PlanarNotConvex,
    "repeated corner");
  CSG_CHECK(shape({ { 0, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 } }) ==
      S::PlanarNotConvex,
    "spike");
  // A pentagram's corners in star order turn one way but wind twice.
  CSG_CHECK(shape({ { 0, 100, 0 }, { 59, -81, 0 }, { -95, 31, 0 }, { 95, 31, 0 },
              { -59, -81, 0 } }) == S::PlanarNotConvex,
    "pentagram");
  CSG_CHECK(shape({ { 0, 0, 5 }, { 0, 3, 5 }, { 0, 3, 8 }, { 0, 1, 9 }, { 0, 0, 8 } }) == S::Convex,
    "pentagon across x");
}
}

int main()
{
  Random random(2026);
  int zeros = 0;
  CheckRandom(random, int64_t(1) << (csg::GridBits - 1), 3000, zeros);
  CheckRandom(random, 2, 3000, zeros);
  CSG_CHECK(zeros > 50, "the tiny grid gives vertices on planes (%d)", zeros);
  CheckDegenerate(random, int64_t(1) << (csg::GridBits - 1), 1000);
  CheckDegenerate(random, 3, 1000);
  CheckEdgePlanes(random, int64_t(1) << (csg::GridBits - 1), 1000);
  CheckEdgePlanes(random, 2, 1000);
  CheckPositions(random, int64_t(1) << (csg::GridBits - 1), 2000);
  CheckPositions(random, 3, 2000);
  CheckGrid();
  CheckPolygons();
  CheckOrderAboutEdge(random, int64_t(1) << (csg::GridBits - 1), 300);
  CheckOrderAboutEdge(random, 2, 300);
  const csg::PredicateCounts& counts = csg::ThreadPredicateCounts();
  std::printf("predicates: %llu decided by the filter, %llu exactly\n",
    static_cast<unsigned long long>(counts.Filtered),
    static_cast<unsigned long long>(counts.Exact));
  CSG_CHECK(counts.Filtered > 0 && counts.Exact > 0, "both paths run");
  return csgtest::Finish("TestExactPredicates");
}
