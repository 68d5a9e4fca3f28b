// SPDX-License-Identifier: BSD-3-Clause
// The result does not depend on F_max (QuickCSG §6.2): every output vertex is found in the one
// leaf that owns it, so leaves of 20 facets and a single leaf holding a whole case give the
// same points and polygons, bit for bit. Leaves of more than 64 facets also take the
// multi-word rows of the leaf's crossing table.
#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <string>

namespace
{
csg::NaryBooleanResult Compute(const csg::PaperCase& c, int leafSize)
{
  const auto f =
    csg::BooleanFunction::Parse(c.Expression, static_cast<int>(c.Inputs.size()), nullptr);
  csg::NaryBooleanOptions options;
  options.LeafSize = leafSize;
  options.NumberOfThreads = 2;
  return csg::ComputeNaryBoolean(c.Inputs, *f, options);
}

void TestLeafSizeInvariance(const char* name, int largeLeaf)
{
  const csg::PaperCase c = csg::MakePaperCase(name, 1);
  const csg::NaryBooleanResult reference = Compute(c, 20);
  CSG_CHECK(reference.Ok && reference.Statistics.Errors == 0 && reference.GetNumberOfPolygons() > 0,
    "%s: leaf size 20: ok %d, %lld errors, %lld polygons", name, reference.Ok,
    (long long)reference.Statistics.Errors, (long long)reference.GetNumberOfPolygons());
  const csgtest::TopologyReport topology =
    csgtest::CheckTopology(reference.Points, reference.PolygonOffsets, reference.PolygonVertices);
  CSG_CHECK(topology.IsClosedManifold(), "%s: leaf size 20: not a closed manifold", name);
  for (int leafSize : { 7, 100, largeLeaf })
  {
    const csg::NaryBooleanResult r = Compute(c, leafSize);
    CSG_CHECK(r.Ok && r.Statistics.Errors == 0, "%s: leaf size %d: ok %d, %lld errors", name,
      leafSize, r.Ok, (long long)r.Statistics.Errors);
    CSG_CHECK(r.Points == reference.Points && r.PolygonOffsets == reference.PolygonOffsets &&
        r.PolygonVertices == reference.PolygonVertices,
      "%s: leaf size %d gives %lld polygons, %zu points; leaf size 20 %lld, %zu", name, leafSize,
      (long long)r.GetNumberOfPolygons(), r.Points.size() / 3,
      (long long)reference.GetNumberOfPolygons(), reference.Points.size() / 3);
  }
}
}

int main()
{
  // cubes30 has 180 quads, at most 360 facets once those that rotation left bent are split:
  // with F_max above that, the root is the only cell, one leaf.
  TestLeafSizeInvariance("cubes30", 400);
  const csg::NaryBooleanResult whole = Compute(csg::MakePaperCase("cubes30", 1), 400);
  CSG_CHECK(whole.Statistics.KdNodes == 1 && whole.Statistics.KdLeaves == 1,
    "cubes30, leaf size 400: %lld cells, %lld leaves (expected the root alone)",
    (long long)whole.Statistics.KdNodes, (long long)whole.Statistics.KdLeaves);
  TestLeafSizeInvariance("sphere-sphere", 400);
  TestLeafSizeInvariance("t2", 300);
  return csgtest::Finish("TestLeafSize");
}
