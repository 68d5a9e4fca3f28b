// SPDX-License-Identifier: BSD-3-Clause
// Issue 5: a plate drilled hole after hole (G = 2) on the benchmark's 9 x 9 grid (coordinates
// rounded to the 4 decimals it writes). Each boolean used to tessellate only the pieces
// of its input facets, so the plate's faces became fans of slivers from its corners across
// the rims; an edge of one passing a few jitter lengths from a new hole's edge gave a folded
// result that the next boolean rejected ("edge used 4 times", at the 24th hole). The mesh must
// stay a closed 2-manifold with the analytic volume at every grouping factor, evaluated hole
// after hole as written and with the chain rebalanced.
#include "csgTestCheck.h"
#include "csgTestTopology.h"
#include "csgTreeToMesh.h"

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int Holes = 30, Segments = 24;

double Rounded(double value)
{
  return std::round(value * 1e4) / 1e4;
}
}

int main()
{
  const double pitch = 190.0 / 9, radius = Rounded(0.3 * pitch);
  csg::Scene scene;
  int32_t node = scene.AddLeaf(scene.AddPrimitive(csg::MakeBox({ 0, 0, 0 }, { 200, 200, 5 })));
  for (int k = 0; k < Holes; ++k)
  {
    const double x = Rounded(5 + pitch * (k % 9 + 0.5)), y = Rounded(5 + pitch * (k / 9 + 0.5));
    const int32_t hole =
      scene.AddLeaf(scene.AddPrimitive(csg::MakeCylinder({ x, y, -1 }, { x, y, 6 }, radius)));
    node = scene.AddOperation(csg::NodeType::Difference, node, hole);
  }
  scene.Root = node;
  scene.Finalize();
  // The plate minus 24-gon prisms of circumradius `radius` through its 5 units.
  const double expected =
    200.0 * 200 * 5 - Holes * 5 * 0.5 * Segments * radius * radius * std::sin(2 * Pi / Segments);

  for (bool rebalance : { false, true })
  {
    for (int g : { 2, 8, 0 })
    {
      csg::TreeToMeshOptions options;
      options.GroupingFactor = g;
      options.Rebalance = rebalance;
      options.Tessellation.Resolution = Segments;
      const char* order = rebalance ? "rebalanced" : "as written";
      const csg::TreeToMeshResult r = csg::TreeToMesh(scene, options);
      CSG_CHECK(r.Ok && r.Errors == 0, "G = %d, %s: %s, %lld errors", g, order,
        r.ErrorMessage.c_str(), static_cast<long long>(r.Errors));
      const csgtest::TopologyReport t =
        csgtest::CheckTopology(r.Surface.Points, r.Surface.FacetOffsets, r.Surface.FacetVertices);
      CSG_CHECK(t.IsClosedManifold() && t.EulerCharacteristic() == 2 - 2 * Holes,
        "G = %d, %s: closed 2-manifold of genus %d (Euler characteristic %lld)", g, order, Holes,
        static_cast<long long>(t.EulerCharacteristic()));
      const double volume = csg::MeshVolume(r.Surface);
      CSG_CHECK(std::fabs(volume - expected) <= 1e-9 * expected,
        "G = %d, %s: volume %.12g, expected %.12g", g, order, volume, expected);
    }
  }
  return csgtest::Finish("TestDrilledPlateCascade");
}
