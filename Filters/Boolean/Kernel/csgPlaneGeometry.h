// SPDX-License-Identifier: BSD-3-Clause
// Plane-based exact geometry, as EMBER (Trettner, Nehring-Wirxel and Kobbelt, 2022) builds
// it: input positions snapped once to an integer grid fitted to the inputs' joint box, each
// facet, edge and KD split an integer plane, each vertex of order 1, 2 or 3 an exact point
// defined by the planes it lies on. The predicates on them are in csgExactPredicates.h.
#ifndef csgPlaneGeometry_h
#define csgPlaneGeometry_h

#include "csgGeometry.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace csg
{
/**
 * Grid coordinates have at most GridBits bits besides the sign. A plane through three grid
 * points then has a normal below 2^83 and an offset below 2^125, so planes and the side of
 * a grid point are exact in 128-bit integers, and the side of an order-3 vertex stays below
 * 2^380 (the 512-bit fallback of csgExactPredicates). The snap moves a point by at most half
 * a step, 2^-(GridBits+1) of the joint box's largest half-extent.
 */
constexpr int GridBits = 40;

using Int128 = __int128;

/** A position on the grid, in steps. */
struct GridPoint
{
  int64_t x[3] = { 0, 0, 0 };
};

/**
 * The grid: step 2^-Exponent in world units, origin (in steps, an integer) near the joint
 * box's centre. The step is never finer than the doubles at the box's farthest corner, so
 * an input coordinate already on the grid snaps to itself and every grid point maps back to
 * a double exactly.
 */
class SnapGrid
{
public:
  /** The grid for inputs whose joint box is `box` (not empty, finite). */
  static SnapGrid Fit(const Box& box);
  GridPoint Snap(const Vec3& p) const;
  Vec3 ToWorld(const GridPoint& p) const;
  /** A homogeneous grid position (x/w, y/w, z/w in steps) in world units, rounded once per
   * operation: within a few units in the last place. */
  Vec3 ToWorld(const double numerator[3], double w) const;
  int GetExponent() const { return this->Exponent; }

private:
  int Exponent = 0;
  double Origin[3] = { 0, 0, 0 };
};

/**
 * The plane n.x + d = 0 in grid coordinates, n pointing to the positive side (out of the
 * solid for a facet). `Mesh` is the input whose symbolic translation moves it (see
 * csgExactPredicates.h); -1 for planes that stay put, such as KD splits.
 */
struct IntPlane
{
  Int128 n[3] = { 0, 0, 0 };
  Int128 d = 0;
  int Mesh = -1;
  /** n and d rounded to doubles (once: converting 128-bit integers is slow), for the filters;
   * Round() sets them, and every function making a plane calls it. */
  double Rounded[4] = { 0, 0, 0, 0 };
  void Round()
  {
    for (int i = 0; i < 3; ++i)
    {
      this->Rounded[i] = ToDouble(this->n[i]);
    }
    this->Rounded[3] = ToDouble(this->d);
  }
  /** Rounded to the nearest double, as static_cast does, one instruction when v fits 64 bits
   * (most edge planes' coefficients) instead of libgcc's 128-bit conversion. */
  static double ToDouble(Int128 v)
  {
    const auto low = static_cast<int64_t>(v);
    return low == v ? static_cast<double>(low) : static_cast<double>(v);
  }
  Int128 Eval(const GridPoint& p) const
  {
    return n[0] * p.x[0] + n[1] * p.x[1] + n[2] * p.x[2] + d;
  }
  bool Degenerate() const { return n[0] == 0 && n[1] == 0 && n[2] == 0; }
};

/** The plane through a, b, c, facing where a -> b -> c turns counter-clockwise; degenerate
 * when they are collinear. */
IntPlane PlaneThrough(const GridPoint& a, const GridPoint& b, const GridPoint& c, int mesh);

/** x[axis] = position (in steps), facing +axis. */
IntPlane AxisPlane(int axis, int64_t position);

/** The axis along which `facet`'s normal is largest: facets are projected along it. */
int DominantAxis(const IntPlane& facet);

/**
 * The plane through the edge a -> b of a counter-clockwise facet that contains the facet's
 * dominant axis, facing out of the facet. A point on the facet's plane is inside a convex
 * facet when it is strictly on the negative side of every edge plane. Its normal stays
 * below 2^42 and its offset below 2^84.
 */
IntPlane EdgePlane(const GridPoint& a, const GridPoint& b, const IntPlane& facet);

/** The plane through a and b that contains the direction of `axis`, normal (b - a) x e_axis,
 * moving with input `mesh`; degenerate when a -> b is along the axis. */
IntPlane AxisEdgePlane(const GridPoint& a, const GridPoint& b, int axis, int mesh);

/**
 * Facets around their common edge a -> b (`facets`, each walking it a -> b where `forward`,
 * else b -> a) in the order their directions away from the edge into them (n x (b - a),
 * reversed for b -> a) turn counter-clockwise about b - a, from the first facet's: indices,
 * exactly. Facets leaving in one direction keep their order.
 */
std::vector<size_t> OrderAboutEdge(const GridPoint& a, const GridPoint& b,
  const std::vector<const IntPlane*>& facets, const std::vector<uint8_t>& forward);

/** The sign of v: -1, 0 or 1. */
template <class T>
int Sign(const T& v)
{
  return (v > 0) - (v < 0);
}

/** The side of `p` with respect to `plane`: 1 positive, -1 negative, 0 on it; decided in
 * doubles where their error bound allows, else exactly in 128 bits. */
inline int Side(const IntPlane& plane, const GridPoint& p)
{
  // Each term is a coefficient rounded once times an exact coordinate, rounded; three sums
  // follow: at most 5 roundings on any path, so |value - exact| < 2 * 5 * 2^-53 * magnitude
  // (the bound of csgExactPredicates.cxx's Approx).
  double value = plane.Rounded[3], magnitude = std::fabs(value);
  for (int i = 0; i < 3; ++i)
  {
    const double term = plane.Rounded[i] * static_cast<double>(p.x[i]);
    value += term;
    magnitude += std::fabs(term);
  }
  const double bound = magnitude * (10 * 0x1p-53);
  return value > bound ? 1 : value < -bound ? -1 : Sign(plane.Eval(p));
}

/**
 * The same side with `p` a point of input `pointMesh`, under the symbolic perturbation of
 * csgExactPredicates.h: 0 only when the point is on the plane and both belong to the same
 * input (or neither moves).
 */
int PerturbedSide(const IntPlane& plane, const GridPoint& p, int pointMesh);

/**
 * Exact classification of an input polygon on the grid (the kernel's input pass):
 * `Planar` when every corner lies on one plane, `Convex` when moreover every corner turns
 * the same way (straight corners allowed), `ZeroArea` when all corners are collinear.
 */
enum class PolygonShape : uint8_t
{
  ZeroArea,
  NotPlanar,
  PlanarNotConvex,
  Convex
};
PolygonShape ClassifyPolygon(const GridPoint* corners, int count);
}

#endif
