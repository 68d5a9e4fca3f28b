// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADMinkowski_h
#define csgOpenSCADMinkowski_h

#include "csgMesh.h"
#include "csgMeshLeaf.h"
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
 * minkowski() of solid children as OpenSCAD computes it: each child is split into convex
 * pieces (itself when convex: sphere, cube and cylinder by construction, anything else by the
 * exact orientation of its points against each facet's plane; else CGAL's
 * convex_decomposition_3 of its Nef polyhedron), the sum of two convex pieces is the hull of
 * their points' sums, and the pieces of the sum are united by the n-ary boolean. Folded child
 * by child; a child that meshes empty is left out, as in OpenSCAD. Null with `error` naming the
 * child when one cannot be split (not a 2-manifold); null without an error when the sum spans no
 * volume. The children are placed under a transform whose translation (`placement`) each of
 * them carries, so the sum carries it once per child: it is taken back from every child after
 * the first.
 */
std::shared_ptr<const MeshLeaf> Minkowski(const Scene& scene,
  const std::vector<OpenSCADFacets>& facets, const std::vector<int32_t>& children,
  const double placement[3], std::string& error);

/**
 * The convex pieces of the solid a closed, consistently oriented mesh bounds (CGAL's
 * convex_decomposition_3, exact), each as its points (x y z ...). False with `error` when the
 * mesh is not a closed 2-manifold CGAL can take.
 */
bool ConvexPieces(
  const Mesh& surface, std::vector<std::vector<double>>& pieces, std::string& error);
}
}

#endif
