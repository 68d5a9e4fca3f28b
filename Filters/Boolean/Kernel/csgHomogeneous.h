// SPDX-License-Identifier: BSD-3-Clause
// The kernel's vertices in exact homogeneous coordinates, in wide integers: what the
// predicates beyond a plane's side (csgExactPredicates, csgCoplanarPredicates) compute with.
#ifndef csgHomogeneous_h
#define csgHomogeneous_h

#include "csgExactPredicates.h"

#include <boost/multiprecision/cpp_int.hpp>

#include <cmath>

namespace csg
{
using Int512 = boost::multiprecision::int512_t;

/** A 128-bit integer widened. */
Int512 Wide(Int128 x);

/** (x, y, z, w) of the vertex in grid steps, exactly: the point is (x, y, z) / w. */
void ExactHomogeneous(const ImplicitPoint& x, Int512 (&h)[4]);

/** The point (x, y, z) / w of exact homogeneous coordinates rounded to the nearest multiple of
 * 2^-PositionFractionBits grid steps, as RoundedPosition rounds a vertex. */
template <class T>
Vec3 RoundedHomogeneous(T (&h)[4])
{
  if (h[3] < 0)
  {
    for (T& coordinate : h)
    {
      coordinate = -coordinate;
    }
  }
  const double scale = std::ldexp(1.0, PositionFractionBits);
  Vec3 rounded;
  for (int i = 0; i < 3; ++i)
  {
    // floor((2 num 2^F + w) / (2 w)), floor division for negative numerators too.
    const T numerator = (h[i] << (PositionFractionBits + 1)) + h[3], denominator = 2 * h[3];
    T quotient = numerator / denominator;
    if (numerator < 0 && quotient * denominator != numerator)
    {
      --quotient;
    }
    rounded[i] = quotient.template convert_to<double>() / scale;
  }
  return rounded;
}

template <class T>
T Det3(const T (&r)[3][3])
{
  return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
    r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
    r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}
}

#endif
