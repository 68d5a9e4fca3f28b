// SPDX-License-Identifier: BSD-3-Clause
// Exact predicates among vertices of one plane, unperturbed (at epsilon = 0, where the
// perturbation's slivers and sheets have no area): whether three lie on one line, their
// orientation in the plane and where two segments cross. In unbounded integers from the
// vertices' homogeneous coordinates; callers filter on the rounded positions first.
#ifndef csgCoplanarPredicates_h
#define csgCoplanarPredicates_h

#include "csgExactPredicates.h"

namespace csg
{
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
