// SPDX-License-Identifier: BSD-3-Clause
// Mesh leaves (polyhedron, hull, minkowski, import): refused when open, turned outward when inside
// out; their membership, ray crossings and traversal against a box primitive of the same solid;
// scene files round trip them; OpenSCAD's polyhedron(), hull(), minkowski() and import() mesh to
// their analytic volumes.
#include "csgMeshLeaf.h"
#include "csgOpenSCADCheck.h"
#include "csgOpenSCADMeshNodes.h"
#include "csgPaperCases.h"
#include "csgRandomScene.h"
#include "csgSceneJSON.h"
#include "csgTestCheck.h"
#include "csgTraversal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace
{
/** The box [lo, hi] as a polygon mesh, facets -z, +z, -y, +y, -x, +x. */
csg::Mesh Box(const csg::Vec3& lo, const csg::Vec3& hi)
{
  const double min[3] = { lo.x, lo.y, lo.z }, max[3] = { hi.x, hi.y, hi.z };
  return csg::MakeBox(min, max);
}

}

int main()
{
  const csg::Vec3 lo(-1, -0.5, 0), hi(1, 1.5, 0.75);
  std::string error;
  const auto leaf = csg::MeshLeaf::Make(Box(lo, hi), &error);
  CSG_CHECK(leaf && leaf->Triangles().size() == 36, "box leaf: %s", error.c_str());
  if (!leaf)
  {
    return csgtest::Finish("TestMeshLeaf");
  }

  // A convex hull is one mesh whatever the order of its points (CGAL's numbering follows memory
  // addresses): the 27 points of a 3 x 3 x 3 lattice, shuffled two ways, give the cube [0, 2]^3
  // as 8 corners and 12 triangles, point for point and triangle for triangle the same.
  {
    std::vector<std::array<double, 3>> lattice;
    for (int i = 0; i < 27; ++i)
    {
      lattice.push_back({ double(i % 3), double(i / 3 % 3), double(i / 9) });
    }
    csg::Mesh hulls[2];
    for (unsigned seed : { 1u, 2u })
    {
      std::shuffle(lattice.begin(), lattice.end(), std::mt19937(seed));
      std::vector<double> points;
      for (const auto& p : lattice)
      {
        points.insert(points.end(), p.begin(), p.end());
      }
      const auto hull = csg::openscad::ConvexHull(points);
      CSG_CHECK(hull != nullptr, "hull of a lattice, order %u", seed);
      if (hull)
      {
        hulls[seed - 1] = hull->Polygons();
      }
    }
    CSG_CHECK(hulls[0].GetNumberOfPoints() == 8 && hulls[0].GetNumberOfFacets() == 12 &&
        std::abs(csg::MeshVolume(hulls[0]) - 8) < 1e-12,
      "hull of a lattice: %lld corners, %lld triangles", (long long)hulls[0].GetNumberOfPoints(),
      (long long)hulls[0].GetNumberOfFacets());
    CSG_CHECK(hulls[0].Points == hulls[1].Points &&
        hulls[0].FacetOffsets == hulls[1].FacetOffsets &&
        hulls[0].FacetVertices == hulls[1].FacetVertices,
      "hull of a lattice: the same mesh from both orders");
  }

  // Inside out as a whole: turned outward. Open, or an edge twice one way: refused.
  {
    csg::Mesh inverted = Box(lo, hi);
    for (int64_t f = 0; f < inverted.GetNumberOfFacets(); ++f)
    {
      std::reverse(inverted.FacetVertices.begin() + inverted.FacetOffsets[f],
        inverted.FacetVertices.begin() + inverted.FacetOffsets[f + 1]);
    }
    const auto outward = csg::MeshLeaf::Make(inverted, &error);
    CSG_CHECK(outward && std::abs(csg::MeshVolume(outward->Polygons()) - 3) < 1e-12,
      "inside-out box turned outward");
    csg::Mesh open = Box(lo, hi);
    open.FacetVertices.resize(open.FacetOffsets[5]);
    open.FacetOffsets.pop_back();
    CSG_CHECK(!csg::MeshLeaf::Make(open, &error) && error.find("not closed") == 0,
      "open box refused: %s", error.c_str());
    csg::Mesh flipped = Box(lo, hi);
    std::reverse(flipped.FacetVertices.begin(), flipped.FacetVertices.begin() + 4);
    CSG_CHECK(!csg::MeshLeaf::Make(flipped, &error) && error.find("not closed") == 0,
      "one facet flipped refused: %s", error.c_str());
    csg::Mesh outside = Box(lo, hi);
    outside.FacetVertices[3] = 8;
    CSG_CHECK(
      !csg::MeshLeaf::Make(outside, &error) && error.find("out of range") != std::string::npos,
      "index out of range refused: %s", error.c_str());
  }

  // The leaf under a transform against the box primitive under the same one: membership, and
  // the traversal of each in a difference with a sphere, ray by ray.
  double rotation[9];
  std::mt19937_64 rng(7);
  csgtest::RandomRotation(rng, rotation);
  const double m[16] = { 1.5 * rotation[0], rotation[1], rotation[2], 0.3, rotation[3], rotation[4],
    rotation[5], -0.2, rotation[6], rotation[7], 0.8 * rotation[8], 0.1, 0, 0, 0, 1 };
  csg::Scene asMesh, asBox;
  for (csg::Scene* s : { &asMesh, &asBox })
  {
    csg::Primitive p = s == &asMesh ? csg::MakeMesh(leaf) : csg::MakeBox(lo, hi);
    csg::SetTransform(p, m);
    const int32_t solid = s->AddLeaf(s->AddPrimitive(p));
    const int32_t ball = s->AddLeaf(s->AddPrimitive(csg::MakeSphere({ 0.9, 1, 0.5 }, 0.7)));
    s->Root = s->AddOperation(csg::NodeType::Difference, solid, ball);
    CSG_CHECK(s->Finalize(&error), "scene: %s", error.c_str());
  }
  int contains = 0, hits = 0, traced = 0;
  csg::TraversalStacks stacks;
  for (int k = 0; k < 2000; ++k)
  {
    const csg::Vec3 p = csgtest::UniformPoint(rng, -2.5, 2.5);
    contains += asMesh.Contains(asMesh.Root, p) != asBox.Contains(asBox.Root, p);
    const csg::Ray ray{ p, csgtest::UniformPoint(rng, -0.8, 0.8) - p };
    const csg::TraversalResult a = csg::Traverse(asMesh, ray, 0, stacks);
    const csg::TraversalResult b = csg::Traverse(asBox, ray, 0, stacks);
    traced += b.Nearest.State != csg::HitState::Miss;
    hits += a.Nearest.State != b.Nearest.State || a.Nearest.Primitive != b.Nearest.Primitive ||
      (b.Nearest.State != csg::HitState::Miss &&
        (std::abs(a.Nearest.T - b.Nearest.T) > 1e-9 * (1 + std::abs(b.Nearest.T)) ||
          csg::Norm(a.Nearest.Normal - b.Nearest.Normal) > 1e-9));
  }
  CSG_CHECK(contains == 0, "%d of 2000 points: mesh leaf and box disagree", contains);
  CSG_CHECK(hits == 0 && traced > 1000, "%d of 2000 rays (%d hits) differ", hits, traced);

  // Faces: the facet a ray crosses is the box face of the same id.
  {
    csg::MeshLeaf::Crossing c;
    CSG_CHECK(leaf->FirstCrossing({ -3, 0, 0.3 }, { 1, 0, 0 }, 0, c) && c.Enter && c.Facet == 4 &&
        std::abs(c.T - 2) < 1e-15,
      "entering -x at t = 2: facet %d t %g", c.Facet, c.T);
    CSG_CHECK(leaf->FirstCrossing({ -3, 0, 0.3 }, { 1, 0, 0 }, 2, c) && !c.Enter && c.Facet == 5 &&
        std::abs(c.T - 4) < 1e-15,
      "leaving +x at t = 4: facet %d t %g", c.Facet, c.T);
    CSG_CHECK(!leaf->FirstCrossing({ -3, 0, 0.3 }, { 1, 0, 0 }, 4, c), "nothing after t = 4");
  }

  // Scene files: a mesh leaf reads back with the same polygons.
  {
    csg::Scene back;
    CSG_CHECK(csg::ReadSceneJSON(csg::WriteSceneJSON(asMesh), back, &error), "round trip: %s",
      error.c_str());
    CSG_CHECK(back.Primitives.size() == 2 && back.Primitives[0].Type == csg::PrimitiveType::Mesh &&
        back.Primitives[0].Mesh->Polygons().FacetVertices == leaf->Polygons().FacetVertices &&
        back.Primitives[0].Mesh->Polygons().Points == leaf->Polygons().Points,
      "mesh leaf round trip");
    const std::string open = R"({"format": "vtkcsg-scene", "version": 1, "primitives": [
      {"type": "mesh", "points": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "faces": [[0,2,1],[0,1,3],[0,3,2]]}],
      "nodes": [{"prim": 0}], "root": 0})";
    CSG_CHECK(!csg::ReadSceneJSON(open, back, &error) && error.find("/primitives/0") == 0,
      "open mesh in a scene file refused: %s", error.c_str());
  }

  // OpenSCAD: polyhedron (faces clockwise from outside), under a scaling mirror, and hull().
  const std::string tetrahedron =
    "polyhedron(points = [[0, 0, 0], [2, 0, 0], [0, 3, 0], [0, 0, 4]], "
    "faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], convexity = 1);";
  csgtest::CheckOpenSCADVolume("tetrahedron", tetrahedron, 4);
  csgtest::CheckOpenSCADVolume("mirrored, scaled tetrahedron",
    "multmatrix([[-2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) " + tetrahedron, 8);
  csgtest::CheckOpenSCADVolume(
    "tetrahedron minus a cube", "difference() { " + tetrahedron + " cube(0.5); }", 4 - 0.125);
  csgtest::CheckOpenSCADVolume("hull of two cubes",
    "hull() { cube(1); multmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) "
    "cube(1); }",
    4);
  // The hull of a difference is that of its exact mesh: the notch takes the corner at the
  // origin, so the hull misses the tetrahedron under the notch's three far corners.
  csgtest::CheckOpenSCADVolume(
    "hull of a notched cube", "hull() difference() { cube(2); cube(1); }", 8 - 1.0 / 6);
  // OpenSCAD's sphere with $fn = 4: rings of 4 points at z = +-r/sqrt(2), radius r/sqrt(2), a
  // square prism of side r and height r sqrt(2); the hull with a copy 3 up is one prism.
  csgtest::CheckOpenSCADVolume("hull of two spheres",
    "hull() { sphere(r = 1, $fn = 4); multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 3], "
    "[0, 0, 0, 1]]) sphere(r = 1, $fn = 4); }",
    3 + std::sqrt(2.0));
  // minkowski() of convex solids: boxes sum to a box; a box and the $fn = 4 sphere above (a
  // square of side 1 turned by 45 degrees, sqrt(2) high) to an octagonal prism: the 2 x 1
  // rectangle grown by the square's half diagonal a = 1 / sqrt(2), corners cut, over
  // 1 + sqrt(2), (3 + 3 sqrt(2)) (1 + sqrt(2)) = 9 + 6 sqrt(2).
  csgtest::CheckOpenSCADVolume(
    "minkowski of boxes", "minkowski() { cube(2); cube([1, 2, 3]); }", 3 * 4 * 5);
  csgtest::CheckOpenSCADVolume("minkowski of a box and a sphere",
    "minkowski() { cube([2, 1, 1]); sphere(r = 1, $fn = 4); }", 9 + 6 * std::sqrt(2.0));
  // Under a turn and a shift: the sum of three unit cubes, [0, 3]^3, turned a quarter about z
  // and moved by (2, 2, 2) once (each child carries the move), against cube(3): [0, 2] x [2, 3]
  // x [2, 3]. Empty when the move is added once per child.
  csgtest::CheckOpenSCADVolume("minkowski placed",
    "intersection() { cube(3); multmatrix([[0, -1, 0, 2], [1, 0, 0, 2], [0, 0, 1, 2], "
    "[0, 0, 0, 1]]) minkowski() { cube(1); cube(1); cube(1); } }",
    2);
  // Of non-convex solids, through their convex pieces: the notch at the origin stays a unit
  // cube, since every point of the notched cube has a coordinate of 1 at least; an L of two
  // boxes grows by a unit cube into an L of area 12, 2 high; a cavity shrinks by the other
  // solid (4.5^3 minus 1.5^3).
  csgtest::CheckOpenSCADVolume("minkowski of a notched cube",
    "minkowski() { difference() { cube(2); cube(1); } cube(0.5); }", 2.5 * 2.5 * 2.5 - 1);
  csgtest::CheckOpenSCADVolume("minkowski of an L",
    "minkowski() { union() { cube([3, 1, 1]); cube([1, 3, 1]); } cube(1); }", 24);
  csgtest::CheckOpenSCADVolume("minkowski with a child that meshes empty",
    "minkowski() { intersection() { cube(1); multmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, "
    "0], [0, 0, 0, 1]]) cube(1); } cube(1); }",
    1);
  csgtest::CheckOpenSCADVolume("minkowski of a hollow cube",
    "minkowski() { difference() { cube(4, center = true); cube(2, center = true); } cube(0.5, "
    "center = true); }",
    4.5 * 4.5 * 4.5 - 1.5 * 1.5 * 1.5);
  // A unit cube whose top corner (1, 1) is lowered by a half: its top quad is warped, so not
  // taken as convex, and goes through the convex pieces of its triangles (along the ridge
  // from (1, 0) to (0, 1), as OpenSCAD's): the corner cut off, 1/12, stays as it is in the sum.
  csgtest::CheckOpenSCADVolume("minkowski of a warped polyhedron",
    "minkowski() { polyhedron(points = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], "
    "[1, 0, 1], [1, 1, 0.5], [0, 1, 1]], faces = [[0, 1, 2, 3], [5, 4, 7, 6], [0, 4, 5, 1], "
    "[1, 5, 6, 2], [3, 2, 6, 7], [0, 3, 7, 4]]); cube(1); }",
    8 - 1.0 / 12);
  csgtest::CheckOpenSCADRefused("open polyhedron",
    "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], "
    "[0, 3, 1], [0, 2, 3]]);",
    "polyhedron: a closed mesh needs at least 4 facets");
  csgtest::CheckOpenSCADRefused("polyhedron index",
    "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], "
    "[0, 3, 1], [0, 2, 3], [1, 3, 9]]);",
    "line 1, column 116: polyhedron: 'faces' must be point ids in 0..3");

  // import(): files beside the .csg, whatever the working directory; STL's repeated corners
  // merged. A unit cube as OFF (quads) and as ASCII STL (triangles), scaled by 2 and moved.
  {
    const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("csgTestMeshLeaf-" + std::to_string(getpid()));
    std::filesystem::create_directories(folder / "parts");
    const csg::Mesh cube = Box({ 0, 0, 0 }, { 1, 1, 1 });
    {
      std::ofstream off(folder / "parts" / "cube.off");
      off << "OFF\n8 6 0\n";
      for (size_t i = 0; i < cube.Points.size(); i += 3)
      {
        off << cube.Points[i] << " " << cube.Points[i + 1] << " " << cube.Points[i + 2] << "\n";
      }
      for (int64_t f = 0; f < cube.GetNumberOfFacets(); ++f)
      {
        off << "4";
        for (int64_t k = cube.FacetOffsets[f]; k < cube.FacetOffsets[f + 1]; ++k)
        {
          off << " " << cube.FacetVertices[k];
        }
        off << "\n";
      }
      std::ofstream stl(folder / "cube.stl");
      stl << "solid cube\n";
      for (int64_t f = 0; f < cube.GetNumberOfFacets(); ++f)
      {
        const int64_t* v = &cube.FacetVertices[cube.FacetOffsets[f]];
        for (const int64_t* t : { v, v + 2 })
        {
          stl << " facet normal 0 0 0\n  outer loop\n";
          for (const int64_t id : { v[0], t == v ? v[1] : v[2], t == v ? v[2] : v[3] })
          {
            stl << "   vertex " << cube.Points[3 * id] << " " << cube.Points[3 * id + 1] << " "
                << cube.Points[3 * id + 2] << "\n";
          }
          stl << "  endloop\n endfacet\n";
        }
      }
      stl << "endsolid cube\n";
      std::ofstream model(folder / "model.csg");
      model << "union() {\n  multmatrix([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]) "
               "import(file = \"parts/cube.off\");\n  multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], "
               "[0, 0, 1, 0], [0, 0, 0, 1]]) import(file = \"cube.stl\", convexity = 2);\n}\n";
      std::ofstream missing(folder / "missing.csg");
      missing << "import(file = \"nowhere.stl\");\n";
      std::ofstream flat(folder / "flat.csg");
      flat << "import(file = \"drawing.dxf\");\n";
    }
    csg::Scene scene;
    std::vector<csg::OpenSCADFacets> facets;
    CSG_CHECK(csg::ReadSceneOpenSCADFile((folder / "model.csg").string(), scene, &error, &facets),
      "imports: %s", error.c_str());
    if (scene.Root >= 0)
    {
      const csg::TreeToMeshResult r = csg::TreeToMesh(scene, csg::TreeToMeshOptions());
      CSG_CHECK(r.Ok && std::abs(csg::MeshVolume(r.Surface) - 9) < 1e-12,
        "imports: volume %.12g, expected 9", csg::MeshVolume(r.Surface));
    }
    CSG_CHECK(!csg::ReadSceneOpenSCADFile((folder / "missing.csg").string(), scene, &error) &&
        error.find("line 1, column 15: import: '") != std::string::npos &&
        error.find("nowhere.stl': not found") != std::string::npos,
      "missing import: %s", error.c_str());
    CSG_CHECK(!csg::ReadSceneOpenSCADFile((folder / "flat.csg").string(), scene, &error) &&
        error.find("only closed meshes") != std::string::npos,
      "2D import: %s", error.c_str());
    csgtest::CheckOpenSCADRefused("import without a folder", "import(file = \"cube.stl\");",
      "import: only in a model read from a file");
    std::filesystem::remove_all(folder);
  }
  return csgtest::Finish("TestMeshLeaf");
}
