// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADResize_h
#define csgOpenSCADResize_h

#include "csgOpenSCADPlanar.h"
#include "csgOpenSCADSyntax.h"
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
 * The scale factors resize(newsize, auto) applies, about the origin, to a child whose
 * bounding box spans `size` (x, y and, with `dimensions` 3, z), by OpenSCAD's rules:
 * - each positive newsize entry sets its axis (negative ones count as 0); `auto` axes of no
 *   newsize take the ratio of the largest entry;
 * - 3D: a newsize entry on an axis the child is flat in leaves the child as it is (OpenSCAD
 *   warns).
 * Fails naming the module on malformed arguments.
 */
void ResizeScale(const Arguments& args, const double size[3], int dimensions, double scale[3]);

/** A 2D child of resize() read in its own coordinates, resized and then put under
 * `placement` (3x4). */
Planar Resize(const Planar& shape, const Arguments& args, const double placement[12]);

enum class Resized : uint8_t
{
  Placed, // the subtree is resized and placed
  Flat,   // the placement flattens it: no volume
  Failed  // `error` says why
};

/**
 * A 3D child of resize(), the subtree at `node` read in its own coordinates: resized by its
 * bounding box (of its leaves' OpenSCAD tessellations below unions, else of its exact mesh:
 * SolidPoints) and then put under `placement`, each of its primitives moved.
 */
Resized Resize(Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  const Arguments& args, const double placement[12], std::string& error);
}
}

#endif
