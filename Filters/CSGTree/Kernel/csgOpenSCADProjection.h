// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADProjection_h
#define csgOpenSCADProjection_h

#include "csgOpenSCADPlanar.h"
#include "csgScene.h"
#include "csgSceneOpenSCAD.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
namespace openscad
{
/**
 * projection(cut) of the solid at `node` of `scene` (read in the projection's own
 * coordinates), as OpenSCAD computes it:
 * - cut = false: the union of its facets projected onto z = 0, each turned counter-clockwise;
 * - cut = true: its section by the plane z = 0, that is, the pieces of the plane's facets in
 *   its exact intersection with the half space below, and its own facets in the plane.
 * False, with the boolean's error, when its mesh fails.
 */
bool Projection(const Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  bool cut, Planar& shape, std::string& error);
}
}

#endif
