// SPDX-License-Identifier: BSD-3-Clause
// A tree that branches by recursion, as OpenSCAD's module-recursion test writes it: a trunk of
// 5-sided cylinders, each with two branches turned 40 degrees and shrunk to 0.7. Cascaded
// (G = 2, 3, 4, 8), an intermediate result rounded to doubles has fins flat on the next
// boolean's grid, which that boolean refuses; the tree is then meshed as one n-ary boolean.
// Every grouping factor must give the closed solid that G = infinity gives, with its volume
// and OpenSCAD's.
#include "csgTestCheck.h"
#include "csgTestTopology.h"
#include "csgTreeToMesh.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr double OpenSCADVolume = 0.2253403; // module-recursion-expected.csg, OpenSCAD 2021

/** Numbers as OpenSCAD's export prints them (6 significant digits). */
std::string Number(double x)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", x);
  return text;
}

/** tree(h, r): a cylinder, then two branches on its top, down to h < 0.3. */
std::string Tree(double h, double r)
{
  if (h < 0.3)
  {
    return "group();";
  }
  const double c = std::cos(40 * M_PI / 180), s = std::sin(40 * M_PI / 180);
  const std::string turnedBack = "multmatrix([[-1, 0, 0, 0], [0, " + Number(-c) + ", " + Number(s) +
    ", 0], [0, " + Number(s) + ", " + Number(c) + ", 0], [0, 0, 0, 1]])";
  const std::string turned = "multmatrix([[1, 0, 0, 0], [0, " + Number(c) + ", " + Number(-s) +
    ", 0], [0, " + Number(s) + ", " + Number(c) + ", 0], [0, 0, 0, 1]])";
  const std::string branch = Tree(0.7 * h, 0.7 * r);
  return "group() { cylinder($fn = 0, $fa = 12, $fs = 2, h = " + Number(h) + ", r1 = " + Number(r) +
    ", r2 = " + Number(r) + ", center = false); multmatrix([[1, 0, 0, 0], [0, 1, 0, " +
    "0], [0, 0, 1, " + Number(h) + "], [0, 0, 0, 1]]) { group() { " + turnedBack + " { " + branch +
    " } " + turned + " { " + branch + " } } } }";
}
}

int main()
{
  csg::Scene scene;
  std::string error;
  std::vector<csg::OpenSCADFacets> facets;
  CSG_CHECK(csg::ReadSceneOpenSCAD("group() { " + Tree(1, 0.2) + " }", scene, &error, &facets),
    "the tree reads: %s", error.c_str());
  CSG_CHECK(scene.Primitives.size() == 15, "15 cylinders, not %zu", scene.Primitives.size());

  double reference = 0;
  for (int g : { 0, 2, 3, 4, 8 })
  {
    csg::TreeToMeshOptions options;
    options.GroupingFactor = g;
    options.PrimitiveTessellation = csg::OpenSCADTessellations(facets);
    const csg::TreeToMeshResult r = csg::TreeToMesh(scene, options);
    CSG_CHECK(r.Ok && r.Errors == 0, "G=%d: %s", g, r.ErrorMessage.c_str());
    if (!r.Ok)
    {
      continue;
    }
    // Branches meet along edges, which the solid walks twice each way.
    const csgtest::TopologyReport t =
      csgtest::CheckTopology(r.Surface.Points, r.Surface.FacetOffsets, r.Surface.FacetVertices);
    CSG_CHECK(t.DegenerateFacets == 0 && t.DuplicatePoints == 0 &&
        csgtest::UnbalancedEdges(r.Surface.FacetOffsets, r.Surface.FacetVertices) == 0,
      "G=%d: closed and oriented", g);
    const double volume = csg::MeshVolume(r.Surface);
    if (g == 0)
    {
      reference = volume;
      // OpenSCAD 2021 snaps to 2^-20 and writes float32: within 1e-4 (the corpus's bound).
      CSG_CHECK(std::abs(volume - OpenSCADVolume) <= 1e-4 * OpenSCADVolume,
        "volume %.12g, OpenSCAD %.12g", volume, OpenSCADVolume);
    }
    CSG_CHECK(std::abs(volume - reference) <= 1e-9 * reference,
      "G=%d: volume %.15g, G=infinity %.15g", g, volume, reference);
    std::printf("G=%d: volume %.12g, %lld booleans%s\n", g, volume, (long long)r.Booleans,
      r.WholeTreeAtOnce ? ", the whole tree again at once" : "");
  }
  return csgtest::Finish("TestRecursiveTreeCascade");
}
