// SPDX-License-Identifier: BSD-3-Clause
// Coplanar facets of different primitives (issue 5, the Satellites dish below Resolution 24):
// a sphere minus the same sphere moved along its axis has, at an even number of rings, both
// equatorial bands in the same vertical planes, overlapping (a jittering kernel left each
// band's edge crossing the other's plane at a point one facet along the edge had and the other
// lacked). Three boxes of OpenSCAD's background-modifier2 test touch face to face. Meshes must
// be closed 2-manifolds; volumes obey V(A - B) = V(A | B) - V(B) to 1e-10 relative (the dish
// is a thin shell, its rounding large beside its volume), and the boxes' union is the sum of
// their volumes to 1e-12.
#include "csgTestCheck.h"
#include "csgTestTopology.h"
#include "csgTreeToMesh.h"

#include <cmath>

namespace
{
csg::TreeToMeshResult Mesh(const csg::Scene& scene, int resolution)
{
  csg::TreeToMeshOptions options;
  options.Tessellation.Resolution = resolution;
  options.GroupingFactor = 0;
  return csg::TreeToMesh(scene, options);
}

bool Closed(const csg::TreeToMeshResult& r)
{
  const csgtest::TopologyReport t =
    csgtest::CheckTopology(r.Surface.Points, r.Surface.FacetOffsets, r.Surface.FacetVertices);
  return r.Ok && r.Surface.GetNumberOfFacets() > 0 && t.IsClosedManifold();
}
}

int main()
{
  const double radius = 0.13, base = 0.2;
  for (int resolution : { 8, 12, 16, 20 })
  {
    csg::Scene dish, both, inner;
    for (csg::Scene* s : { &dish, &both })
    {
      const int32_t a =
        s->AddLeaf(s->AddPrimitive(csg::MakeSphere({ 0, 0, base + 0.3 * radius }, radius)));
      const int32_t b =
        s->AddLeaf(s->AddPrimitive(csg::MakeSphere({ 0, 0, base + 0.6 * radius }, radius)));
      s->Root =
        s->AddOperation(s == &dish ? csg::NodeType::Difference : csg::NodeType::Union, a, b);
      s->Finalize();
    }
    inner.Root =
      inner.AddLeaf(inner.AddPrimitive(csg::MakeSphere({ 0, 0, base + 0.6 * radius }, radius)));
    inner.Finalize();
    const csg::TreeToMeshResult difference = Mesh(dish, resolution), sum = Mesh(both, resolution),
                                b = Mesh(inner, resolution);
    CSG_CHECK(Closed(difference) && Closed(sum), "dish at %d segments: difference %s, union %s",
      resolution, Closed(difference) ? "closed" : "not closed",
      Closed(sum) ? "closed" : "not closed");
    const double expected = csg::MeshVolume(sum.Surface) - csg::MeshVolume(b.Surface);
    const double volume = csg::MeshVolume(difference.Surface);
    CSG_CHECK(std::fabs(volume - expected) <= 1e-10 * expected,
      "dish at %d segments: volume %.12g, expected %.12g", resolution, volume, expected);
  }

  csg::Scene boxes;
  const int32_t floor =
    boxes.AddLeaf(boxes.AddPrimitive(csg::MakeBox({ -30, -10, -10 }, { 40, 40, -8 })));
  const int32_t side =
    boxes.AddLeaf(boxes.AddPrimitive(csg::MakeBox({ 40, -10, -10 }, { 42, 42, 20 })));
  const int32_t back =
    boxes.AddLeaf(boxes.AddPrimitive(csg::MakeBox({ -30, 40, -10 }, { 40, 42, 20 })));
  boxes.Root = boxes.AddOperation(
    csg::NodeType::Union, boxes.AddOperation(csg::NodeType::Union, floor, side), back);
  boxes.Finalize();
  const csg::TreeToMeshResult r = Mesh(boxes, 32);
  const double volume = csg::MeshVolume(r.Surface),
               expected = 70.0 * 50 * 2 + 2.0 * 52 * 30 + 70.0 * 2 * 30;
  CSG_CHECK(Closed(r) && std::fabs(volume - expected) <= 1e-12 * expected,
    "touching boxes: %s, volume %.12g, expected %.12g", Closed(r) ? "closed" : "not closed", volume,
    expected);
  return csgtest::Finish("TestCoincidentFacets");
}
