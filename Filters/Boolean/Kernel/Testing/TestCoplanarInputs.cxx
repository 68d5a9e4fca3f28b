// SPDX-License-Identifier: BSD-3-Clause
// CAD inputs share planes: a box stacked on a box, a pocket flush with a face, boxes
// overlapping by half, solids of one input touching along an edge (boxes on a coarse grid:
// TestGridBoxSweep). The symbolic perturbation of the exact predicates makes the KD exploration
// generic; the result must still be the regularized boolean: exact volume, a closed 2-manifold
// with shared points, and no zero-thickness skin left over a flush pocket.
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <cmath>
#include <string>

namespace
{
csg::NaryBooleanResult Run(const std::vector<csg::Mesh>& inputs, const char* expression)
{
  csg::ParseError error;
  auto f = csg::BooleanFunction::Parse(expression, static_cast<int>(inputs.size()), &error);
  return csg::ComputeNaryBoolean(inputs, *f, {});
}

csg::Mesh Box(double x0, double y0, double z0, double x1, double y1, double z1)
{
  const double lo[3] = { x0, y0, z0 }, hi[3] = { x1, y1, z1 };
  return csg::MakeBox(lo, hi);
}

void Check(const std::string& name, const std::vector<csg::Mesh>& inputs, const char* expression,
  double volume, int genus0Shells)
{
  const csg::NaryBooleanResult r = Run(inputs, expression);
  const csgtest::TopologyReport t =
    csgtest::CheckTopology(r.Points, r.PolygonOffsets, r.PolygonVertices);
  const double v = csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices);
  CSG_CHECK(r.Ok && r.Statistics.Errors == 0, "%s: %lld errors", name.c_str(),
    (long long)r.Statistics.Errors);
  CSG_CHECK(
    std::abs(v - volume) <= 1e-12, "%s: volume %.15g, expected %.15g", name.c_str(), v, volume);
  CSG_CHECK(t.IsClosedManifold(),
    "%s: not a closed manifold (unmatched %lld, repeated %lld, duplicate points %lld)",
    name.c_str(), (long long)t.UnmatchedEdges, (long long)t.RepeatedEdges,
    (long long)t.DuplicatePoints);
  CSG_CHECK(t.EulerCharacteristic() == 2 * genus0Shells, "%s: Euler characteristic %lld",
    name.c_str(), (long long)t.EulerCharacteristic());
}
}

/**
 * One input that is two cubes touching along an edge (a closed surface whose edge is walked
 * twice each way, as an earlier boolean leaves it), with a box across that edge.
 */
void CheckTouchingCubes()
{
  csg::Mesh touching = Box(0, 0, 0, 1, 1, 1);
  const csg::Mesh second = Box(1, 1, 0, 2, 2, 1);
  std::vector<int64_t> ids;
  for (int64_t p = 0; p < second.GetNumberOfPoints(); ++p)
  {
    const double* q = &second.Points[3 * p];
    int64_t id = -1;
    for (int64_t o = 0; o < touching.GetNumberOfPoints() && id < 0; ++o)
    {
      const double* r = &touching.Points[3 * o];
      id = r[0] == q[0] && r[1] == q[1] && r[2] == q[2] ? o : -1;
    }
    ids.push_back(id >= 0 ? id : touching.AddPoint(q[0], q[1], q[2]));
  }
  for (int64_t f = 0; f < second.GetNumberOfFacets(); ++f)
  {
    std::vector<int64_t> facet;
    for (int64_t k = second.FacetOffsets[f]; k < second.FacetOffsets[f + 1]; ++k)
    {
      facet.push_back(ids[second.FacetVertices[k]]);
    }
    touching.AddFacet(facet.begin(), facet.end());
  }
  const csg::Mesh across = Box(0.5, 0.5, 0.25, 1.5, 1.5, 0.75);
  const struct
  {
    const char* Expression;
    double Volume;
  } cases[] = { { "0 | 1", 2.25 }, { "0 - 1", 1.75 }, { "0 & 1", 0.25 }, { "1 - 0", 0.25 } };
  for (const auto& c : cases)
  {
    const csg::NaryBooleanResult r = Run({ touching, across }, c.Expression);
    const int64_t unbalanced = csgtest::UnbalancedEdges(r.PolygonOffsets, r.PolygonVertices);
    const double v = csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices);
    CSG_CHECK(
      r.Ok && r.Statistics.Errors == 0 && unbalanced == 0 && std::abs(v - c.Volume) <= 1e-12,
      "touching cubes %s: %s, %lld errors, %lld unbalanced edges, volume %.15g", c.Expression,
      r.ErrorMessage.c_str(), (long long)r.Statistics.Errors, (long long)unbalanced, v);
  }
}

int main()
{
  const csg::Mesh cube = Box(0, 0, 0, 1, 1, 1);
  Check("stacked union", { cube, Box(0, 0, 1, 1, 1, 2) }, "0 | 1", 2.0, 1);
  Check("stacked intersection", { cube, Box(0, 0, 1, 1, 1, 2) }, "0 & 1", 0.0, 0);
  Check("half overlap union", { cube, Box(0.5, 0, 0, 1.5, 1, 1) }, "0 | 1", 1.5, 1);
  Check("half overlap intersection", { cube, Box(0.5, 0, 0, 1.5, 1, 1) }, "0 & 1", 0.5, 1);
  Check("half overlap difference", { cube, Box(0.5, 0, 0, 1.5, 1, 1) }, "0 - 1", 0.5, 1);
  Check("boss on a face", { cube, Box(0.2, 0.2, 1, 0.8, 0.8, 1.5) }, "0 | 1", 1.18, 1);
  Check("A - A", { cube, cube }, "0 - 1", 0.0, 0);

  // A pocket flush with the top face opens it: a torus-like genus-0 cup, and no facet of the
  // pocket's top may remain (it would be a skin of zero thickness over the opening).
  const csg::Mesh pocket = Box(0.25, 0.25, 0.5, 0.75, 0.75, 1);
  Check("flush pocket", { cube, pocket }, "0 - 1", 1 - 0.125, 1);
  const csg::NaryBooleanResult r = Run({ cube, pocket }, "0 - 1");
  int skin = 0;
  for (int64_t p = 0; p < r.GetNumberOfPolygons(); ++p)
  {
    bool top = r.InputIndex[p] == 1;
    for (int64_t k = r.PolygonOffsets[p]; k < r.PolygonOffsets[p + 1] && top; ++k)
    {
      top = r.Points[3 * r.PolygonVertices[k] + 2] == 1.0;
    }
    skin += top;
  }
  CSG_CHECK(skin == 0, "flush pocket: %d polygons of a skin", skin);
  CheckTouchingCubes();
  return csgtest::Finish("TestCoplanarInputs");
}
