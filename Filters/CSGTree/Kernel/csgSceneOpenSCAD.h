// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgSceneOpenSCAD_h
#define csgSceneOpenSCAD_h

#include "csgScene.h"

#include <string>
#include <vector>

namespace csg
{
/**
 * OpenSCAD's facet controls of one primitive, as written in the file ($fn, $fa, $fs;
 * OpenSCAD's defaults otherwise). Ray tracing ignores them; tessellation uses them.
 */
struct OpenSCADFacets
{
  double Fn = 0, Fa = 12, Fs = 2;
};

/**
 * Imports OpenSCAD's exported CSG tree (`openscad -o model.csg model.scad`): a file of
 * literal-argument module instantiations, which is what the export writes.
 *
 * Supported, with OpenSCAD's meaning:
 *   - union(), group(), render(): union of the children; the top level is a union too.
 *   - intersection(), difference() (first child minus the others).
 *   - multmatrix(m): affine 4x4, composed down the tree (projective rows are an error).
 *   - color(c, alpha): [r, g, b(, a)], a CSS/SVG name or "#rgb[a]" / "#rrggbb[aa]";
 *     the innermost colour is stored on the primitives (Primitive::Color).
 *   - sphere(r | d), cube(size, center), cylinder(h, r | r1, r2 | d | d1, d2, center):
 *     r1 != r2 gives a cone (frustum). $fn/$fa/$fs are returned in *facets.
 *   - polyhedron(points, faces): a mesh leaf (csgMeshLeaf.h), refused when not closed.
 *   - import(file): a closed mesh file (STL, OFF, OBJ, PLY) relative to `importDirectory`, a
 *     mesh leaf; an error without a directory (a text not read from a file).
 *   - hull(): the convex hull of the children's points (their exact mesh's where they hold
 *     more than unions), a mesh leaf; the children's primitives tessellated by their $fn.
 *     Of 2D children, their convex polygon.
 *   - minkowski(): of convex solids, the hull of their points' sums (a mesh leaf); a child
 *     that is not convex, or 2D children, are an error naming the node.
 *   - 2D: square, circle, polygon(points, paths), 2D union, difference, intersection and
 *     multmatrix (its 2D part), offset(r | delta, chamfer), with Clipper (csgOpenSCADPlanar.h);
 *     linear_extrude(height, center, twist, slices, scale) and rotate_extrude(angle, start)
 *     make mesh leaves of them (csgOpenSCADExtrusion.h). An operation takes the dimension of
 *     its first child with geometry; children of the other one are empty ones, as in
 *     OpenSCAD; a model that is 2D as a whole is an error.
 *   - Modifiers: '#' keeps the subtree; '%' and '*' drop it (removed from the parent's
 *     children, as OpenSCAD's evaluator does); '!' makes the first marked subtree the
 *     whole model, without its enclosing transforms and colours.
 *   - // and block comments; a child statement without braces (`multmatrix(m) cube(1);`).
 *
 * Empty solids follow OpenSCAD: a primitive without volume (r, h or a size <= 0, a singular
 * or non-finite composed transform) is empty; a number argument that is inf or nan counts as
 * not given, as OpenSCAD reads it (cylinder(r = inf) has the default radius); union ignores empty
 * children, intersection with an empty child is empty, difference with an empty first child is
 * empty, an operation without children is empty. A model that is empty as a whole is an
 * error, since a Scene has at least one primitive.
 *
 * Any other construct (surface, projection, resize, text, .scad language
 * statements, ...) is an error naming the construct. Unknown named arguments are ignored, as
 * OpenSCAD does with a warning.
 *
 * Parsing is iterative: nesting depth is limited by memory only (vector literals, which
 * are parsed recursively, by a fixed depth). n-ary operations fold left, as in the JSON
 * format; only nodes and primitives under the root are kept, in file order.
 *
 * On failure returns false and sets *error to "line L, column C: <what is wrong>".
 * facets, when given, receives one entry per primitive of the scene.
 */
bool ReadSceneOpenSCAD(const std::string& text, Scene& scene, std::string* error,
  std::vector<OpenSCADFacets>* facets = nullptr, const std::string* importDirectory = nullptr);

/** The same on a file, whose folder import() files are relative to; errors are prefixed by
 * the path ("model.csg: line 3, ..."). */
bool ReadSceneOpenSCADFile(const std::string& path, Scene& scene, std::string* error,
  std::vector<OpenSCADFacets>* facets = nullptr);
}

#endif
