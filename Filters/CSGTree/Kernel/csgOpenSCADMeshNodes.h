// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADMeshNodes_h
#define csgOpenSCADMeshNodes_h

#include "csgMeshLeaf.h"
#include "csgOpenSCADSyntax.h"
#include "csgScene.h"
#include "csgSceneOpenSCAD.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace csg
{
namespace openscad
{
/**
 * polyhedron(points, faces) (or the older triangles =) as a mesh leaf in world space under
 * the composed `transform` (3x4). OpenSCAD lists a face's points clockwise seen from outside;
 * a polyhedron listed the other way round throughout is turned outward. Null (empty, as in
 * OpenSCAD) without points or faces; fails naming the module on malformed arguments or a
 * polyhedron that is not closed.
 */
std::shared_ptr<const MeshLeaf> Polyhedron(
  const Arguments& args, const double transform[12], int line, int column);

/**
 * import(file) of a closed mesh (STL, OFF, OBJ or PLY, by CGAL's polygon soup readers, its
 * coincident points merged) as a mesh leaf under `transform`; the file is relative to
 * `directory`. Fails naming the module and the file when it cannot be read, is not a
 * regular file, is of another format (2D DXF and SVG, 3MF, AMF) or is not closed.
 */
std::shared_ptr<const MeshLeaf> Import(const Arguments& args, const std::string& directory,
  const double transform[12], int line, int column);

/**
 * The surface of the solid at `node` of `scene` in world space: a leaf's tessellation under
 * OpenSCAD's rule (`facets` per primitive), else the subtree's exact mesh (CSG -> mesh).
 * False, with the boolean's error, when that mesh fails.
 */
bool Surface(const Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  Mesh& surface, std::string& error);

/**
 * The points of the solid at `node` of `scene` in world space, tessellated under OpenSCAD's
 * rule (`facets` per primitive): the leaves' own points below unions, else the vertices of
 * the subtree's exact mesh (CSG -> mesh), appended to `points`. What hull() of the subtree
 * needs. False, with the boolean's error, when that mesh fails.
 */
bool SolidPoints(const Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  std::vector<double>& points, std::string& error);

/**
 * The convex hull of `points` (x y z ...) with CGAL's convex_hull_3, exact predicates, on the
 * points HullCandidates leaves (those that may be hull vertices); null
 * when they span no volume (OpenSCAD's hull of flat or no points renders nothing).
 */
std::shared_ptr<const MeshLeaf> ConvexHull(const std::vector<double>& points);
}
}

#endif
