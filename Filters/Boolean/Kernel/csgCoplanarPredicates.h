// SPDX-License-Identifier: BSD-3-Clause
// Exact predicates among vertices of one plane, unperturbed (at epsilon = 0, where the
// perturbation's slivers and sheets have no area): whether three lie on one line, their
// orientation in the plane and where two segments cross. In unbounded integers from the
// vertices' homogeneous coordinates; callers filter on the rounded positions first.
#ifndef csgCoplanarPredicates_h
#define csgCoplanarPredicates_h

#include "csgExactPredicates.h"

#include <array>
#include <cstdint>

namespace csg
{
/** An output position in lattice units (2^-PositionFractionBits grid steps): exact integers. */
using LatticePoint = std::array<int64_t, 3>;

/** The lattice point of a rounded position in grid steps (exact in doubles). */
LatticePoint ToLattice(const Vec3& steps);

/** The orientation of the exact points that a, b, c were rounded from, projected along `axis`
 * as Orientation projects, where their lattice points settle it: rounding moves a coordinate
 * by half a unit at most. 0 where it does not (the exact points decide). */
int RoundedOrientation(
  const LatticePoint& a, const LatticePoint& b, const LatticePoint& c, int axis);

/** Whether the three vertices lie on one line. */
bool Collinear(const ImplicitPoint& a, const ImplicitPoint& b, const ImplicitPoint& c);

/** The orientation of a, b, c projected along `axis` onto the coordinates axis + 1, axis + 2
 * (mod 3): 1 counter-clockwise, -1 clockwise, 0 on one line. */
int Orientation(const ImplicitPoint& a, const ImplicitPoint& b, const ImplicitPoint& c, int axis);

/** Where the line through a and b meets the line through c and d, all four on `plane` and the
 * lines crossing in it: in grid steps, rounded as RoundedPosition rounds a vertex. */
Vec3 RoundedCrossing(const ImplicitPoint& a, const ImplicitPoint& b, const ImplicitPoint& c,
  const ImplicitPoint& d, const IntPlane& plane);
}

#endif
