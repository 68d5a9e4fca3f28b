// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgSceneJSON_h
#define csgSceneJSON_h

#include "csgScene.h"

#include <string>

namespace csg
{
/**
 * The canonical scene file, `.csg.json`, flat so that million-primitive and million-level
 * trees load without recursion:
 *
 *   {"format": "vtkcsg-scene", "version": 1,
 *    "primitives": [{"type": "sphere", "center": [x, y, z], "radius": r}, ...],
 *    "nodes": [{"prim": 0}, {"op": "difference", "children": [2, 0, 1]}, ...],
 *    "root": k}
 *
 * Primitive fields: sphere center/radius; box min/max; cylinder p0/p1/radius; cone
 * p0/p1/r0/r1; torus center/axis/major/minor; halfspace point/normal; mesh points ([x, y, z]
 * each) and faces (point ids counter-clockwise seen from outside; closed); each optionally
 * "transform" (16 numbers, row-major affine 4x4, world from object) and "color" (3 or 4
 * numbers in [0, 1]). Operations are union, intersection, difference with two or more
 * children, folded left: difference [a, b, c] is (a - b) - c.
 *
 * File node i is scene node i; the inner nodes of a fold are appended after the file's.
 */

/**
 * Parses a scene and finalizes it. On failure returns false and sets *error to
 * "<JSON pointer of the offending value>: <what is wrong>", e.g.
 * "/primitives/3/radius: must be a positive finite number".
 */
bool ReadSceneJSON(const std::string& text, Scene& scene, std::string* error);
bool ReadSceneJSONFile(const std::string& path, Scene& scene, std::string* error);

/** One primitive or node per line, numbers written so that they read back exactly. */
std::string WriteSceneJSON(const Scene& scene);
bool WriteSceneJSONFile(const std::string& path, const Scene& scene, std::string* error);
}

#endif
