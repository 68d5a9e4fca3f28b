// SPDX-License-Identifier: BSD-3-Clause
// Exact predicates on the vertices of the n-ary boolean (orders 2 and 3; order 1 is in
// csgPlaneGeometry.h): the side of a vertex with respect to a plane, decided by a
// floating-point filter with a proven error bound and, when the filter cannot tell, again
// in 512-bit integers (Boost.Multiprecision).
//
// Degeneracies are decided by a symbolic perturbation (simulation of simplicity): input m is
// translated by eps_m * (1, delta, delta^2), with infinitesimals ordered
//   1 >> eps_0 >> eps_0 delta >> eps_0 delta^2 >> eps_1 >> ... ,
// planes of Mesh -1 (KD splits) staying put. Every side value is linear in the translations,
// so its sign is the sign of the first non-zero coefficient in that order: deterministic,
// and non-zero whenever the plane belongs to an input that none of the vertex's own planes
// belongs to.
#ifndef csgExactPredicates_h
#define csgExactPredicates_h

#include "csgPlaneGeometry.h"

namespace csg
{
/** How the predicates of this thread were decided since the last reset. */
struct PredicateCounts
{
  uint64_t Filtered = 0; // decided in floating point
  uint64_t Exact = 0;    // the filter could not tell: decided in integers
};
PredicateCounts& ThreadPredicateCounts();

/** Adds to `filtered` and `exact` what this thread decides while `work` runs (which must not
 * wait on other tasks: a waiting thread may run them and count theirs). */
template <class Work>
void CountPredicates(int64_t& filtered, int64_t& exact, Work&& work)
{
  const PredicateCounts before = ThreadPredicateCounts();
  work();
  const PredicateCounts& after = ThreadPredicateCounts();
  filtered += static_cast<int64_t>(after.Filtered - before.Filtered);
  exact += static_cast<int64_t>(after.Exact - before.Exact);
}

/**
 * The side of the order-2 vertex where the segment p -> q crosses `cut` (the segment is not
 * parallel to it) with respect to `plane`: 1 positive, -1 negative, 0 on it.
 */
int Side(const IntPlane& plane, const GridPoint& p, const GridPoint& q, const IntPlane& cut);

/** The same with the segment belonging to input `segmentMesh`, under the perturbation. */
int PerturbedSide(const IntPlane& plane, const GridPoint& p, const GridPoint& q, int segmentMesh,
  const IntPlane& cut);

/** The side of the order-3 vertex where a, b and c meet (their normals are independent). */
int Side(const IntPlane& plane, const IntPlane& a, const IntPlane& b, const IntPlane& c);

/** The same under the perturbation. */
int PerturbedSide(const IntPlane& plane, const IntPlane& a, const IntPlane& b, const IntPlane& c);

/** The sign of det(n_a, n_b, n_c) = n_a . (n_b x n_c), decided by a filter first. */
int TripleSign(const IntPlane& a, const IntPlane& b, const IntPlane& c);

/** Whether the normals of a, b and c are independent: the three planes meet in one point. */
bool MeetInPoint(const IntPlane& a, const IntPlane& b, const IntPlane& c);

/** World positions of the vertices, rounded at the end (within a few units in the last
 * place of the box's largest coordinate). */
Vec3 Position(const SnapGrid& grid, const GridPoint& p, const GridPoint& q, const IntPlane& cut);
Vec3 Position(const SnapGrid& grid, const IntPlane& a, const IntPlane& b, const IntPlane& c);

/**
 * A vertex by what defines it: order 0 a grid point that stays put (a probe), order 1 a
 * point of input Mesh, order 2 the segment P -> Q of input Mesh crossing Planes[0], order 3
 * where Planes[0..2] meet. The planes are not owned.
 */
struct ImplicitPoint
{
  int Order = 0;
  int Mesh = -1;
  GridPoint P, Q;
  const IntPlane* Planes[3] = { nullptr, nullptr, nullptr };
  // Homogeneous coordinates (x, y, z, w) in doubles with their error bound's terms (see
  // Approx in the .cxx), set by Prepare: a side test is then one filtered dot product.
  double H[4] = { 0, 0, 0, 0 };
  double Magnitude[4] = { 0, 0, 0, 0 };
  int Rounding = 0;
  bool Prepared = false;
};

/** Computes the filtered homogeneous coordinates of a vertex once defined. */
void Prepare(ImplicitPoint& x);

/** The perturbed side of any vertex (see above). */
int PerturbedSide(const IntPlane& plane, const ImplicitPoint& x);

/** Its position in grid steps, within an eighth of a step (for filters). */
Vec3 ApproximatePosition(const ImplicitPoint& x);

/** Whether its filtered coordinates put it certainly outside the closed `box` (grid steps),
 * without the exact fallback that ApproximatePosition may need. */
bool CertainlyOutside(const ImplicitPoint& x, const Box& box);

/**
 * The perturbed side of a vertex at `approximate` (ApproximatePosition) with respect to
 * AxisEdgePlane(a, b, axis, mesh): from the approximate position where that settles it,
 * else with the plane built.
 */
int PerturbedAxisEdgeSide(const GridPoint& a, const GridPoint& b, int axis, int mesh,
  const ImplicitPoint& x, const Vec3& approximate);

/** Output positions are multiples of 2^-PositionFractionBits grid steps: below 2^52 for
 * grid coordinates below 2^40, so exact in doubles. */
constexpr int PositionFractionBits = 12;

/** Its position in grid steps rounded to the nearest such multiple, decided exactly: vertices
 * that are the same point get the same position, whatever defines them. */
Vec3 RoundedPosition(const ImplicitPoint& x);
}

#endif
