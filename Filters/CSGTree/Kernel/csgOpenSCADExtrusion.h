// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADExtrusion_h
#define csgOpenSCADExtrusion_h

#include "csgMeshLeaf.h"
#include "csgOpenSCADPlanar.h"

#include <memory>

namespace csg
{
namespace openscad
{
/**
 * linear_extrude(height, center, twist, slices, scale) of `shape` as OpenSCAD builds it:
 * slices layers (OpenSCAD's default where not given), each turned by -twist / slices and
 * scaled towards `scale`, their walls split
 * into triangles along OpenSCAD's diagonals (the shorter one; they decide a twisted solid's
 * volume), placed
 * in the world by `placement` (3x4). Null when empty (no area, height <= 0).
 */
std::shared_ptr<const MeshLeaf> LinearExtrude(const Planar& shape, const Arguments& args,
  const OpenSCADFacets& facets, const double placement[12], int line, int column);

/**
 * rotate_extrude(angle, start) of `shape` (x the radius, y the height) around z, in
 * OpenSCAD's number of steps (its fragments of the largest radius, times angle / 360), caps
 * at both ends of a partial turn. Fails when the shape crosses the axis; null when empty.
 */
std::shared_ptr<const MeshLeaf> RotateExtrude(const Planar& shape, const Arguments& args,
  const OpenSCADFacets& facets, const double placement[12], int line, int column);
}
}

#endif
