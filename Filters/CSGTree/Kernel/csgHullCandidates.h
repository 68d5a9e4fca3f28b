// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgHullCandidates_h
#define csgHullCandidates_h

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <vector>

namespace csg
{
namespace openscad
{
using HullPoint = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

/**
 * The Akl–Toussaint throw-away, in 3D and in parallel: the points extreme along 26
 * directions (axes, face and space diagonals) span a polytope inside the convex hull, so a
 * point strictly inside it (exact orientation tests, a static filter first) cannot be a hull
 * vertex. Returns the others, in input order: the same hull, from far fewer points where
 * they fill a volume (a million in a cube: about 1 %). Where the extremes span no volume,
 * all the points.
 */
std::vector<HullPoint> HullCandidates(const std::vector<HullPoint>& points);
}
}

#endif
