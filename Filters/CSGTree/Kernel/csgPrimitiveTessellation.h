// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgPrimitiveTessellation_h
#define csgPrimitiveTessellation_h

#include "csgMesh.h"
#include "csgScene.h"

#include <cstdint>
#include <vector>

namespace csg
{
/** How finely curved primitives are cut into facets. */
struct TessellationOptions
{
  int Resolution = 32;       // segments of a full circle, used when ChordTolerance is 0
  double ChordTolerance = 0; // > 0: largest distance from a chord to its arc, world units
  // OpenSCAD's $fn / $fa / $fs rule (get_fragments_from_r) when OpenSCADFragments is set,
  // on the radius as written (OpenSCAD tessellates before applying the multmatrix).
  double Fn = 0, Fa = 12, Fs = 2;
  bool OpenSCADFragments = false;
};

/** Segments of a circle of radius r under `options`, at least 3. */
int CircleSegments(double radius, const TessellationOptions& options);

/** OpenSCAD's GRID_FINE: lengths below it count as zero in its fragment rules. */
constexpr double OpenSCADGridFine = 1e-8;

/**
 * A primitive as a closed, outward-oriented polyhedron in world space, with the ray tracer's
 * face id of every facet (box 0..5 = -x, +x, -y, +y, -z, +z; cylinder and cone 0 side, 1 cap
 * at p0, 2 cap at p1; mesh leaf its facet; others 0). Spheres follow OpenSCAD's layout (rings at
 * half steps, flat polar caps), cylinders and cones its circle vertices, so meshes match
 * OpenSCAD's. A halfspace has no finite mesh: it is cut to a box around `bounds` (the scene's
 * finite part).
 */
Mesh TessellatePrimitive(const Primitive& primitive, const TessellationOptions& options,
  const Box& bounds, std::vector<int32_t>& faceIds);
}

#endif
