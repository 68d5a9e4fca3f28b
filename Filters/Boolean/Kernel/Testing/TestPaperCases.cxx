// SPDX-License-Identifier: BSD-3-Clause
// The generators behind the benchmarks and the kernel tests: closed 2-manifolds, outward,
// planar facets, and volumes/areas against closed forms of the polyhedra and of the smooth
// solids they approximate.
#include "csgPaperCases.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace
{
constexpr double Pi = 3.14159265358979323846;

bool Near(double value, double expected, double relative)
{
  return std::abs(value - expected) <= relative * std::abs(expected);
}

csgtest::TopologyReport Topology(const csg::Mesh& m)
{
  return csgtest::CheckTopology(m.Points, m.FacetOffsets, m.FacetVertices);
}

/** Largest distance of a facet's corners from the plane through its first three corners. */
double MaxNonPlanarity(const csg::Mesh& m)
{
  double worst = 0;
  const double* p = m.Points.data();
  for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
  {
    const int64_t* v = m.FacetVertices.data() + m.FacetOffsets[f];
    const int64_t n = m.FacetOffsets[f + 1] - m.FacetOffsets[f];
    const double *a = p + 3 * v[0], *b = p + 3 * v[1], *c = p + 3 * v[2];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double normal[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
      u[0] * w[1] - u[1] * w[0] };
    const double length =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    for (int64_t k = 3; k < n; ++k)
    {
      const double* q = p + 3 * v[k];
      worst = std::max(worst,
        std::abs(
          normal[0] * (q[0] - a[0]) + normal[1] * (q[1] - a[1]) + normal[2] * (q[2] - a[2])) /
          length);
    }
  }
  return worst;
}

void TestBox()
{
  const double lo[3] = { -1, 0.5, 2 }, hi[3] = { 3, 1.5, 4.5 };
  const csg::Mesh box = csg::MakeBox(lo, hi);
  const auto t = Topology(box);
  CSG_CHECK(t.IsClosedManifold(), "box not a closed manifold");
  CSG_CHECK(t.EulerCharacteristic() == 2, "box Euler %lld", (long long)t.EulerCharacteristic());
  CSG_CHECK(box.GetNumberOfFacets() == 6, "box facets %lld", (long long)box.GetNumberOfFacets());
  CSG_CHECK(csg::MeshVolume(box) == 4.0 * 1.0 * 2.5, "box volume %.17g", csg::MeshVolume(box));
  CSG_CHECK(csg::MeshArea(box) == 2 * (4.0 * 1.0 + 4.0 * 2.5 + 1.0 * 2.5), "box area %.17g",
    csg::MeshArea(box));
}

/** The UV sphere's horizontal slices are regular s-gons with a circumradius linear in z on
 * each band, so every band is a frustum of a regular pyramid. */
void PolyhedralSphere(double r, int slices, int stacks, double* volume, double* area)
{
  *volume = 0;
  *area = 0;
  const double polygon = 0.5 * slices * std::sin(2 * Pi / slices); // area of the unit s-gon
  const double halfAngle = Pi / slices;
  for (int k = 0; k < stacks; ++k)
  {
    const double r0 = r * std::sin(Pi * k / stacks), z0 = r * std::cos(Pi * k / stacks);
    const double r1 = r * std::sin(Pi * (k + 1) / stacks), z1 = r * std::cos(Pi * (k + 1) / stacks);
    const double h = z0 - z1;
    *volume += polygon * h * (r0 * r0 + r0 * r1 + r1 * r1) / 3;
    // Isosceles trapezoids: chords 2 r sin(pi/s), height between the chords' midpoints.
    const double slant = std::hypot((r0 - r1) * std::cos(halfAngle), h);
    *area += slices * (r0 + r1) * std::sin(halfAngle) * slant;
  }
}

void TestSphere()
{
  const double center[3] = { 0.25, -1, 3 };
  for (const auto& [slices, stacks] : { std::pair<int, int>{ 8, 4 }, { 40, 20 }, { 140, 70 } })
  {
    const double r = 1.5;
    const csg::Mesh sphere = csg::MakeUVSphere(center, r, slices, stacks);
    const auto t = Topology(sphere);
    CSG_CHECK(t.IsClosedManifold(), "sphere %dx%d not a closed manifold", slices, stacks);
    CSG_CHECK(
      t.EulerCharacteristic() == 2, "sphere Euler %lld", (long long)t.EulerCharacteristic());
    CSG_CHECK(sphere.GetNumberOfFacets() == int64_t(slices) * stacks, "sphere facets %lld",
      (long long)sphere.GetNumberOfFacets());
    CSG_CHECK(
      MaxNonPlanarity(sphere) < 1e-13, "sphere facet off plane by %g", MaxNonPlanarity(sphere));

    double exactVolume, exactArea;
    PolyhedralSphere(r, slices, stacks, &exactVolume, &exactArea);
    const double volume = csg::MeshVolume(sphere), area = csg::MeshArea(sphere);
    CSG_CHECK(Near(volume, exactVolume, 1e-12), "sphere volume %.17g, polyhedral %.17g", volume,
      exactVolume);
    CSG_CHECK(Near(area, exactArea, 1e-12), "sphere area %.17g, polyhedral %.17g", area, exactArea);
    // Inscribed polyhedron: below the ball, with a deficit of the order of the squared
    // angular resolution (the 1/6 expansion of sin and cos, with margin).
    const double ball = 4.0 / 3.0 * Pi * r * r * r;
    const double h = std::pow(2 * Pi / slices, 2) + std::pow(Pi / stacks, 2);
    CSG_CHECK(volume < ball && volume > ball * (1 - h / 2), "sphere %dx%d volume %.17g, ball %.17g",
      slices, stacks, volume, ball);
  }
}

void TestTorus()
{
  const double center[3] = { 1, 2, -0.5 };
  const double axes[3][3] = { { 0, 0, 1 }, { 1, 2, 3 }, { -0.3, 0.9, 0.01 } };
  for (const auto& axis : axes)
  {
    for (const auto& [major, minor] : { std::pair<int, int>{ 6, 3 }, { 40, 20 }, { 200, 100 } })
    {
      const double R = 2, r = 0.5;
      const csg::Mesh torus = csg::MakeTorus(center, axis, R, r, major, minor);
      const auto t = Topology(torus);
      CSG_CHECK(t.IsClosedManifold(), "torus %dx%d not a closed manifold", major, minor);
      CSG_CHECK(
        t.EulerCharacteristic() == 0, "torus Euler %lld", (long long)t.EulerCharacteristic());
      CSG_CHECK(torus.GetNumberOfFacets() == int64_t(major) * minor, "torus facets %lld",
        (long long)torus.GetNumberOfFacets());
      CSG_CHECK(
        MaxNonPlanarity(torus) < 1e-13, "torus facet off plane by %g", MaxNonPlanarity(torus));

      // Horizontal slices of one segment are sectors between two chords of radii linear in
      // the height, so a segment holds sin(2 pi / M) times the meridian polygon's first
      // moment about the axis: V = M sin(2 pi / M) R A_polygon.
      const double meridian = 0.5 * minor * r * r * std::sin(2 * Pi / minor);
      const double exactVolume = major * std::sin(2 * Pi / major) * R * meridian;
      const double volume = csg::MeshVolume(torus);
      CSG_CHECK(Near(volume, exactVolume, 1e-12), "torus volume %.17g, polyhedral %.17g", volume,
        exactVolume);

      // Quads are isosceles trapezoids between the chords of two neighbouring minor angles.
      double exactArea = 0;
      for (int j = 0; j < minor; ++j)
      {
        const double rho0 = R + r * std::cos(2 * Pi * j / minor);
        const double rho1 = R + r * std::cos(2 * Pi * (j + 1) / minor);
        const double dz = r * (std::sin(2 * Pi * (j + 1) / minor) - std::sin(2 * Pi * j / minor));
        exactArea += major * (rho0 + rho1) * std::sin(Pi / major) *
          std::hypot((rho1 - rho0) * std::cos(Pi / major), dz);
      }
      CSG_CHECK(Near(csg::MeshArea(torus), exactArea, 1e-12), "torus area %.17g, polyhedral %.17g",
        csg::MeshArea(torus), exactArea);

      // Against the smooth torus 2 pi^2 R r^2: each sin(x)/x factor loses at most x^2/6.
      const double smooth = 2 * Pi * Pi * R * r * r;
      const double h = (std::pow(2 * Pi / major, 2) + std::pow(2 * Pi / minor, 2)) / 6;
      CSG_CHECK(volume < smooth && volume > smooth * (1 - h),
        "torus %dx%d volume %.17g, smooth %.17g", major, minor, volume, smooth);
    }
  }
}

void TestPaperCase(const std::string& name, int64_t targetFacets, int inputs)
{
  const csg::PaperCase c = csg::MakePaperCase(name, 7);
  CSG_CHECK(c.Name == name && !c.Expression.empty() && !c.Description.empty(), "%s: metadata",
    name.c_str());
  CSG_CHECK(
    static_cast<int>(c.Inputs.size()) == inputs, "%s: %zu inputs", name.c_str(), c.Inputs.size());
  int64_t facets = 0;
  for (size_t i = 0; i < c.Inputs.size(); ++i)
  {
    const csg::Mesh& m = c.Inputs[i];
    facets += m.GetNumberOfFacets();
    const auto t = Topology(m);
    CSG_CHECK(t.IsClosedManifold(), "%s input %zu not a closed manifold", name.c_str(), i);
    CSG_CHECK(csg::MeshVolume(m) > 0, "%s input %zu not outward", name.c_str(), i);
  }
  CSG_CHECK(std::abs(facets - targetFacets) <= targetFacets / 50, "%s: %lld facets, target %lld",
    name.c_str(), (long long)facets, (long long)targetFacets);
  std::printf("%-14s %2d inputs %8lld facets  %s\n", name.c_str(), inputs, (long long)facets,
    c.Expression.c_str());

  const csg::PaperCase again = csg::MakePaperCase(name, 7);
  bool same = again.Inputs.size() == c.Inputs.size();
  for (size_t i = 0; same && i < c.Inputs.size(); ++i)
  {
    same = again.Inputs[i].Points == c.Inputs[i].Points &&
      again.Inputs[i].FacetVertices == c.Inputs[i].FacetVertices;
  }
  CSG_CHECK(same, "%s: not deterministic for one seed", name.c_str());
}

/** Pairs of inputs whose bounding boxes overlap: a cheap lower bound on how entangled a random
 * case is. */
int OverlappingPairs(const csg::PaperCase& c)
{
  std::vector<std::array<double, 6>> boxes;
  for (const csg::Mesh& m : c.Inputs)
  {
    std::array<double, 6> b{ { 1e300, 1e300, 1e300, -1e300, -1e300, -1e300 } };
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      b[i % 3] = std::min(b[i % 3], m.Points[i]);
      b[3 + i % 3] = std::max(b[3 + i % 3], m.Points[i]);
    }
    boxes.push_back(b);
  }
  int pairs = 0;
  for (size_t i = 0; i < boxes.size(); ++i)
  {
    for (size_t j = i + 1; j < boxes.size(); ++j)
    {
      bool overlap = true;
      for (int k = 0; k < 3; ++k)
      {
        overlap = overlap && boxes[i][k] < boxes[j][3 + k] && boxes[j][k] < boxes[i][3 + k];
      }
      pairs += overlap;
    }
  }
  return pairs;
}

void TestPaperCases()
{
  TestPaperCase("t1", 40000, 50);
  TestPaperCase("t2", 3500, 50);
  TestPaperCase("sphere-sphere", 19600, 2);
  TestPaperCase("cubes30", 180, 30);
  TestPaperCase("t1-100k", 100000, 50);
  if (std::getenv("CSG_TEST_LARGE"))
  {
    TestPaperCase("t1-1m", 1000000, 50); // a few seconds of topology checks: opt-in
  }
  else
  {
    const csg::PaperCase big = csg::MakePaperCase("t1-1m", 7);
    int64_t facets = 0;
    for (const csg::Mesh& m : big.Inputs)
    {
      facets += m.GetNumberOfFacets();
    }
    CSG_CHECK(facets == 1000000, "t1-1m: %lld facets", (long long)facets);
  }

  const std::vector<std::string> names = csg::PaperCaseNames();
  CSG_CHECK(names.size() == 6, "%zu case names", names.size());
  for (const std::string& name : names)
  {
    CSG_CHECK(!csg::MakePaperCase(name).Inputs.empty(), "listed case %s is empty", name.c_str());
  }
  CSG_CHECK(csg::MakePaperCase("no-such-case").Inputs.empty(), "unknown name gave inputs");

  const csg::PaperCase t1 = csg::MakePaperCase("t1", 1), other = csg::MakePaperCase("t1", 2);
  CSG_CHECK(t1.Inputs[0].Points != other.Inputs[0].Points, "seed ignored");
  // The refined versions hold the same tori: same centre (mean of the points) per input.
  const csg::PaperCase fine = csg::MakePaperCase("t1-100k", 1);
  double worst = 0;
  for (size_t i = 0; i < t1.Inputs.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      double a = 0, b = 0;
      for (size_t p = k; p < t1.Inputs[i].Points.size(); p += 3)
      {
        a += t1.Inputs[i].Points[p];
      }
      for (size_t p = k; p < fine.Inputs[i].Points.size(); p += 3)
      {
        b += fine.Inputs[i].Points[p];
      }
      worst = std::max(worst,
        std::abs(a / t1.Inputs[i].GetNumberOfPoints() - b / fine.Inputs[i].GetNumberOfPoints()));
    }
  }
  CSG_CHECK(worst < 1e-12, "t1-100k tori moved from t1's by %g", worst);
  // T1 is entangled (most tori near several others) and T2 tori all share one centre.
  CSG_CHECK(OverlappingPairs(t1) > 150, "t1: only %d overlapping pairs", OverlappingPairs(t1));
  const csg::PaperCase t2 = csg::MakePaperCase("t2", 1);
  CSG_CHECK(OverlappingPairs(t2) == 50 * 49 / 2, "t2: %d overlapping pairs", OverlappingPairs(t2));
}
}

int main()
{
  TestBox();
  TestSphere();
  TestTorus();
  TestPaperCases();
  return csgtest::Finish("TestPaperCases");
}
