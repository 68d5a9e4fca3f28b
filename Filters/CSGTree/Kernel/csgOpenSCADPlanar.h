// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADPlanar_h
#define csgOpenSCADPlanar_h

#include "csgOpenSCADSyntax.h"
#include "csgSceneOpenSCAD.h"

#include <array>
#include <cstdint>
#include <vector>

namespace csg
{
namespace openscad
{
using Point2 = std::array<double, 2>;

/**
 * A 2D shape of OpenSCAD's language (its Polygon2d): outlines that neither cross nor
 * overlap, outer ones counter-clockwise and holes clockwise, as Clipper (the library OpenSCAD
 * itself uses) leaves them after every operation. Coordinates are those of the enclosing
 * extrusion's plane: the 2D part of the transforms in between is applied.
 */
struct Planar
{
  std::vector<std::vector<Point2>> Outlines;
  bool Empty() const { return this->Outlines.empty(); }
};

/** square(size, center), circle(r | d) with its facet controls, polygon(points, paths), under
 * the 2D part of `transform` (3x4). Fails naming the module on malformed arguments. */
Planar Square(const Arguments& args, const double transform[12]);
Planar Circle(const Arguments& args, const OpenSCADFacets& facets, const double transform[12]);
Planar Polygon(const Arguments& args, const double transform[12]);

enum class PlanarOperation : uint8_t
{
  Union,
  Intersection,
  Difference // the first minus the others
};

/** The operation on the children (empty ones included, with OpenSCAD's meaning). */
Planar Combine(PlanarOperation operation, const std::vector<const Planar*>& children);

/** hull() of 2D children: the convex polygon around their points (CGAL's convex_hull_2). */
Planar ConvexHull2(const std::vector<const Planar*>& children);

/**
 * minkowski() of 2D children as OpenSCAD's applyMinkowski computes it: every outline of the sum
 * so far convolved with every outline of the next child (Clipper's MinkowskiSum), the insides
 * filled with copies of each moved to a corner of every outer outline of the other, all united.
 * The children are placed under a transform whose translation (`placement`: x, y) each of them
 * carries, so the sum carries it once per child: it is taken back from every child after the
 * first.
 */
Planar MinkowskiSum2(const std::vector<const Planar*>& children, const double placement[2]);

/** The union of polygons in the plane (facets projected onto z = 0), each counted
 * counter-clockwise whichever way it runs, its turn decided exactly; polygons seen edge-on
 * bound nothing. */
Planar UnionOfPolygons(const std::vector<std::vector<Point2>>& polygons);

/** offset(r | delta, chamfer) with OpenSCAD's meaning: round joins for r (arcs by the facet
 * controls), mitred or chamfered ones for delta. */
Planar Offset(const Planar& shape, const Arguments& args, const OpenSCADFacets& facets);

/** The shape under the 2D part of `transform` (3x4), outlines oriented again after a mirror. */
Planar Transformed(const Planar& shape, const double transform[12]);

/** The shape with outlines that touch at a point (as Clipper leaves an outline and a hole)
 * joined there, each visit of the point between the two ways that bound one angle of the region,
 * so that a solid built on the outlines is closed around it. */
Planar Spliced(const Planar& shape);

/** The shape's triangles over its outlines' points numbered one outline after the other,
 * counter-clockwise (a corner where outlines meet: the visit whose angle holds the triangle);
 * false when the tessellator fails. */
bool Triangulate(const Planar& shape, std::vector<int32_t>& triangles);
}
}

#endif
