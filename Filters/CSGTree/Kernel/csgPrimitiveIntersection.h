// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgPrimitiveIntersection_h
#define csgPrimitiveIntersection_h

#include "csgScene.h"

namespace csg
{
/** The points Origin + t Direction; Direction need not be unit length. */
struct Ray
{
  Vec3 Origin, Direction;
};

/** Where a ray crosses a primitive surface: unit outward world normal and face id. */
struct Crossing
{
  double T = 0;
  Vec3 Normal;
  int32_t Face = 0;
};

/**
 * A maximal range of t inside the (open) primitive. Entry.T is -inf and Exit.T is +inf
 * where the ray never leaves a halfspace on that side; those crossings have no normal.
 */
struct Interval
{
  Crossing Entry, Exit;
};

/** A torus is crossed at most four times: two intervals; every other type at most one. */
constexpr int MaxPrimitiveIntervals = 2;

/**
 * The intervals of the whole line (all t, not only t > 0) inside the primitive, in
 * increasing t; returns how many (0 to MaxPrimitiveIntervals). Computed in object space
 * through the inverse transform, which leaves t unchanged; normals go back through the
 * inverse transpose. Tangent contacts give no interval. A mesh leaf, whose crossings are
 * not bounded in number, gives none here: FirstCrossing serves every type.
 */
int IntersectPrimitive(
  const Primitive& primitive, const Ray& ray, Interval out[MaxPrimitiveIntervals]);

/**
 * The first crossing of the surface with t > tMin, and whether the ray enters the solid there
 * (Kensler's classification of a leaf hit); false when there is none. A halfspace's
 * never-ending inside gives an exit at t = +inf.
 */
bool FirstCrossing(
  const Primitive& primitive, const Ray& ray, double tMin, Crossing& crossing, bool& enter);
}

#endif
