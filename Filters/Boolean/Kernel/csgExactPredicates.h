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

/**
 * The side of the order-2 vertex where the segment p -> q crosses `cut` (the segment is not
 * parallel to it) with respect to `plane`: 1 positive, -1 negative, 0 on it.
 */
int Side(const IntPlane& plane, const GridPoint& p, const GridPoint& q, const IntPlane& cut);

/** The same with the segment belonging to input `segmentMesh`, under the perturbation. */
int PerturbedSide(
  const IntPlane& plane, const GridPoint& p, const GridPoint& q, int segmentMesh, const IntPlane& cut);

/** The side of the order-3 vertex where a, b and c meet (their normals are independent). */
int Side(const IntPlane& plane, const IntPlane& a, const IntPlane& b, const IntPlane& c);

/** The same under the perturbation. */
int PerturbedSide(const IntPlane& plane, const IntPlane& a, const IntPlane& b, const IntPlane& c);

/** Whether the normals of a, b and c are independent: the three planes meet in one point. */
bool MeetInPoint(const IntPlane& a, const IntPlane& b, const IntPlane& c);

/** World positions of the vertices, rounded at the end (within a few units in the last
 * place of the box's largest coordinate). */
Vec3 Position(const SnapGrid& grid, const GridPoint& p, const GridPoint& q, const IntPlane& cut);
Vec3 Position(const SnapGrid& grid, const IntPlane& a, const IntPlane& b, const IntPlane& c);
}

#endif
