// SPDX-License-Identifier: BSD-3-Clause
// The topology pass: non-convex input polygons are triangulated, convex ones kept, and every
// kind of bad input is refused with a message naming the input, never a crash (an input the
// common grid flattens, next to one 10^30 times larger, among them).
#include "csgGeometry.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
/** An L-shaped prism: two non-convex hexagonal caps and six quads, volume 3 * height. */
csg::Mesh LPrism(double z0, double z1)
{
  const double xy[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
  csg::Mesh m;
  for (double z : { z0, z1 })
  {
    for (const auto& p : xy)
    {
      m.AddPoint(p[0], p[1], z);
    }
  }
  m.AddFacet({ 5, 4, 3, 2, 1, 0 });   // bottom, seen from below
  m.AddFacet({ 6, 7, 8, 9, 10, 11 }); // top
  for (int64_t k = 0; k < 6; ++k)
  {
    const int64_t n = (k + 1) % 6;
    m.AddFacet({ k, n, n + 6, k + 6 });
  }
  return m;
}

csg::NaryBooleanResult Run(const std::vector<csg::Mesh>& inputs, const char* expression)
{
  csg::ParseError error;
  auto f = csg::BooleanFunction::Parse(expression, static_cast<int>(inputs.size()), &error);
  return csg::ComputeNaryBoolean(inputs, *f, csg::NaryBooleanOptions());
}

/**
 * The unit cube in triangles with edge c -> d split at q, 2^-60 from c: closer than the grid's
 * step, as a boolean's result keeps vertices where its inputs nearly met.
 */
csg::Mesh CubeWithSubStepEdge()
{
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 1, 1 };
  const csg::Mesh box = csg::MakeBox(lo, hi);
  csg::Mesh m;
  m.Points = box.Points;
  // Triangles of the box's quads, split along the diagonal from their first corner.
  std::vector<std::array<int64_t, 3>> triangles;
  for (int64_t f = 0; f < box.GetNumberOfFacets(); ++f)
  {
    const int64_t* v = &box.FacetVertices[box.FacetOffsets[f]];
    for (int64_t k = 1; k + 1 < box.FacetOffsets[f + 1] - box.FacetOffsets[f]; ++k)
    {
      triangles.push_back({ v[0], v[k], v[k + 1] });
    }
  }
  // The first triangle's edge from its corner 0 to corner 1, and q on it.
  const int64_t c = triangles[0][0], d = triangles[0][1];
  const double t = std::ldexp(1.0, -60);
  const int64_t q = m.AddPoint(m.Points[3 * c] + t * (m.Points[3 * d] - m.Points[3 * c]),
    m.Points[3 * c + 1] + t * (m.Points[3 * d + 1] - m.Points[3 * c + 1]),
    m.Points[3 * c + 2] + t * (m.Points[3 * d + 2] - m.Points[3 * c + 2]));
  for (const auto& tri : triangles)
  {
    bool split = false;
    for (int k = 0; k < 3 && !split; ++k)
    {
      const int64_t a = tri[k], b = tri[(k + 1) % 3], x = tri[(k + 2) % 3];
      if ((a == c && b == d) || (a == d && b == c))
      {
        m.AddFacet({ a, q, x });
        m.AddFacet({ q, b, x });
        split = true;
      }
    }
    if (!split)
    {
      m.AddFacet({ tri[0], tri[1], tri[2] });
    }
  }
  return m;
}

void ExpectRefused(const std::string& name, const std::vector<csg::Mesh>& inputs,
  const char* expression, const std::string& mention)
{
  const csg::NaryBooleanResult r = Run(inputs, expression);
  CSG_CHECK(!r.Ok && r.GetNumberOfPolygons() == 0 && r.Points.empty(),
    "%s: refused with an empty result", name.c_str());
  CSG_CHECK(r.ErrorMessage.find(mention) != std::string::npos, "%s: message '%s' mentions '%s'",
    name.c_str(), r.ErrorMessage.c_str(), mention.c_str());
}
}

int main()
{
  // Non-convex caps: the L-prism against a box through its notch.
  const csg::Mesh l = LPrism(0, 1);
  CSG_CHECK(std::abs(csg::MeshVolume(l) - 3) < 1e-12, "L-prism volume %g", csg::MeshVolume(l));
  const double lo[3] = { 0.5, 0.5, 0.25 }, hi[3] = { 1.5, 1.5, 0.75 };
  const csg::Mesh box = csg::MakeBox(lo, hi); // 0.5 of it lies in the L's notch
  const struct
  {
    const char* Expression;
    double Volume;
  } cases[] = { { "0 | 1", 3 + 0.125 }, { "0 & 1", 0.375 }, { "0 - 1", 3 - 0.375 },
    { "1 - 0", 0.125 } };
  for (const auto& c : cases)
  {
    const csg::NaryBooleanResult r = Run({ l, box }, c.Expression);
    const csgtest::TopologyReport t =
      csgtest::CheckTopology(r.Points, r.PolygonOffsets, r.PolygonVertices);
    CSG_CHECK(r.Ok && r.Statistics.Errors == 0, "L %s: %s", c.Expression, r.ErrorMessage.c_str());
    const double v = csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices);
    CSG_CHECK(std::abs(v - c.Volume) < 1e-12, "L %s: volume %.15g, expected %.15g", c.Expression, v,
      c.Volume);
    CSG_CHECK(t.IsClosedManifold(), "L %s: closed 2-manifold", c.Expression);
  }
  // Points the snap puts on one grid point are one point: the cube with an edge shorter than
  // the step alone, and against a box, exactly.
  const csg::Mesh cube = CubeWithSubStepEdge();
  const double half[3] = { 0.5, 0.5, 0.5 }, far[3] = { 1.5, 1.5, 1.5 };
  const csg::Mesh corner = csg::MakeBox(half, far);
  const struct
  {
    const char* Expression;
    double Volume;
  } welds[] = { { "0", 1 }, { "0 | 1", 1.875 }, { "0 - 1", 0.875 } };
  for (const auto& c : welds)
  {
    csg::ParseError error;
    auto f = csg::BooleanFunction::Parse(c.Expression, 2, &error);
    const csg::NaryBooleanResult r = csg::ComputeNaryBoolean({ cube, corner }, *f, {});
    const double v = r.Ok ? csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices) : NAN;
    CSG_CHECK(r.Ok && std::abs(v - c.Volume) < 1e-12, "sub-step edge, %s: volume %.15g (%s)",
      c.Expression, v, r.ErrorMessage.c_str());
  }
  // Facets come back as whole input cells: the L's caps keep their cell ids after triangulation.
  const csg::NaryBooleanResult alone = Run({ l }, "0");
  int caps = 0;
  for (int64_t p = 0; p < alone.GetNumberOfPolygons(); ++p)
  {
    caps += alone.InputCellId[p] < 2;
  }
  CSG_CHECK(caps == 8, "two hexagonal caps become 4 triangles each, got %d", caps);

  // Bad inputs.
  csg::Mesh open = box;
  open.FacetVertices.resize(open.FacetOffsets[5]);
  open.FacetOffsets.pop_back();
  ExpectRefused("open mesh", { l, open }, "0 | 1", "input 1");
  csg::Mesh nan = box;
  nan.Points[4] = std::numeric_limits<double>::quiet_NaN();
  ExpectRefused("NaN", { nan, l }, "0 | 1", "input 0");
  csg::Mesh inverted = box;
  std::reverse(
    inverted.FacetVertices.begin(), inverted.FacetVertices.begin() + inverted.FacetOffsets[1]);
  ExpectRefused("one facet reversed", { l, inverted }, "0 | 1", "consistently oriented");
  ExpectRefused("empty", { l, csg::Mesh() }, "0 | 1", "input 1 is empty");
  csg::Mesh bowtie;
  // A figure of eight with lobes of different sizes, and the same polygon reversed.
  for (const auto& p :
    { csg::Vec3(0, 0, 0), csg::Vec3(2, 2, 0), csg::Vec3(2, 0, 0), csg::Vec3(0, 1, 0) })
  {
    bowtie.AddPoint(p.x, p.y, p.z);
  }
  bowtie.AddFacet({ 0, 1, 2, 3 });
  bowtie.AddFacet({ 3, 2, 1, 0 });
  ExpectRefused("self-intersecting polygon", { bowtie }, "0", "self-intersecting");
  csg::Mesh missing = box;
  missing.FacetVertices[0] = 99;
  ExpectRefused("missing point", { missing }, "0", "missing point");
  // A box 10^30 times larger: the common grid's step flattens the L, and the message says why.
  const double hugeLo[3] = { -1e30, -1e30, -1e30 }, hugeHi[3] = { 1e30, 1e30, 1e30 };
  ExpectRefused("spans apart", { l, csg::MakeBox(hugeLo, hugeHi) }, "0 | 1", "input 0 spans 2");
  csg::ParseError error;
  const auto one = csg::BooleanFunction::Parse("0", 1, &error);
  const csg::NaryBooleanResult none = csg::ComputeNaryBoolean({}, *one, csg::NaryBooleanOptions());
  CSG_CHECK(!none.Ok && none.ErrorMessage.find("0 were given") != std::string::npos,
    "no input: '%s'", none.ErrorMessage.c_str());
  return csgtest::Finish("TestTopologyPass");
}
