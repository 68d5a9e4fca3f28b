// SPDX-License-Identifier: BSD-3-Clause
// Ray-primitive intervals against point membership for every primitive type, with and
// without transforms: samples along each ray are inside exactly when inside an interval;
// crossings have unit outward normals facing against entering rays; face ids name the
// face the crossing lies on; the torus stays accurate for rays starting far away.
#include "csgPrimitiveIntersection.h"
#include "csgRandomScene.h"
#include "csgTestCheck.h"

#include <cmath>

using csg::PrimitiveType;
using csg::Ray;
using csg::Vec3;

namespace
{
/** Whether the crossing's object-space point lies on the face its id names. */
bool OnFace(const csg::Primitive& p, const csg::Crossing& c, const Ray& ray)
{
  const Vec3 x = ray.Origin + c.T * ray.Direction;
  const Vec3 q = p.HasTransform ? csg::TransformPoint(p.Inverse, x) : x;
  const double tol = 1e-9;
  switch (p.Type)
  {
    case PrimitiveType::Box:
    {
      const int axis = c.Face / 2;
      return std::fabs(q[axis] - ((c.Face & 1) ? p.B : p.A)[axis]) < tol;
    }
    case PrimitiveType::Cylinder:
    case PrimitiveType::Cone:
    {
      const Vec3 axis = p.B - p.A;
      const double s = csg::Dot(q - p.A, axis) / csg::Dot(axis, axis);
      if (c.Face != 0)
      {
        return std::fabs(s - (c.Face == 1 ? 0 : 1)) < tol;
      }
      const double radius = csg::Norm(q - p.A - s * axis);
      return std::fabs(radius - (p.R0 + s * (p.R1 - p.R0))) < tol;
    }
    default:
      return c.Face == 0;
  }
}

void TestType(std::mt19937_64& rng, PrimitiveType type)
{
  int samples = 0, wrongSamples = 0, crossings = 0, wrongCrossings = 0, intervals = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const csg::Primitive p = csgtest::RandomPrimitive(rng, type);
    for (int k = 0; k < 50; ++k)
    {
      Ray ray;
      ray.Origin = csgtest::Uniform(rng, 0, 1) < 0.8 ? 4.0 * csgtest::UnitVector(rng)
                                                     : csgtest::UniformPoint(rng, -1.5, 1.5);
      ray.Direction = csgtest::Uniform(rng, 0.5, 2) *
        csg::Normalized(csgtest::UniformPoint(rng, -1.2, 1.2) - ray.Origin);
      csg::Interval in[csg::MaxPrimitiveIntervals];
      const int n = csg::IntersectPrimitive(p, ray, in);
      intervals += n;
      for (int i = 0; i < n; ++i)
      {
        CSG_CHECK(in[i].Entry.T < in[i].Exit.T && (i == 0 || in[i - 1].Exit.T < in[i].Entry.T),
          "%s: intervals out of order", csg::PrimitiveTypeName(type));
        for (const bool entry : { true, false })
        {
          const csg::Crossing& c = entry ? in[i].Entry : in[i].Exit;
          if (!std::isfinite(c.T))
          {
            continue;
          }
          // Skip grazing crossings: there the side probes below are ill-posed.
          const double cosine = csg::Dot(c.Normal, csg::Normalized(ray.Direction));
          if (std::fabs(cosine) < 0.05)
          {
            continue;
          }
          ++crossings;
          const Vec3 x = ray.Origin + c.T * ray.Direction;
          const bool ok = std::fabs(csg::Norm(c.Normal) - 1) < 1e-12 && (cosine < 0) == entry &&
            csg::PrimitiveContains(p, x - 1e-6 * c.Normal) &&
            !csg::PrimitiveContains(p, x + 1e-6 * c.Normal) && OnFace(p, c, ray);
          wrongCrossings += !ok;
        }
      }
      // Membership along the ray, away from the crossings.
      for (int j = 0; j < 64; ++j)
      {
        const double t = csgtest::Uniform(rng, -3, 8);
        bool inside = false, near = false;
        for (int i = 0; i < n; ++i)
        {
          inside = inside || (in[i].Entry.T < t && t < in[i].Exit.T);
          near = near || std::fabs(t - in[i].Entry.T) < 1e-7 || std::fabs(t - in[i].Exit.T) < 1e-7;
        }
        if (!near)
        {
          ++samples;
          wrongSamples += inside != csg::PrimitiveContains(p, ray.Origin + t * ray.Direction);
        }
      }
    }
  }
  std::printf("%-9s %6d intervals, %6d crossings (%d wrong), %7d samples (%d wrong)\n",
    csg::PrimitiveTypeName(type), intervals, crossings, wrongCrossings, samples, wrongSamples);
  CSG_CHECK(wrongCrossings == 0 && wrongSamples == 0 && intervals > 1000, "%s",
    csg::PrimitiveTypeName(type));
}

void TestSpecialCases()
{
  csg::Interval in[csg::MaxPrimitiveIntervals];
  // A halfspace holding a parallel ray: the whole line.
  const auto half = csg::MakeHalfspace(Vec3(0, 0, 0), Vec3(0, 0, 1));
  CSG_CHECK(csg::IntersectPrimitive(half, Ray{ Vec3(0, 0, -1), Vec3(1, 0, 0) }, in) == 1 &&
      std::isinf(in[0].Entry.T) && std::isinf(in[0].Exit.T),
    "parallel halfspace");
  CSG_CHECK(csg::IntersectPrimitive(half, Ray{ Vec3(0, 0, 1), Vec3(1, 0, 0) }, in) == 0,
    "outside halfspace");
  CSG_CHECK(csg::IntersectPrimitive(half, Ray{ Vec3(0, 0, 2), Vec3(0, 0, -1) }, in) == 1 &&
      in[0].Entry.T == 2 && std::isinf(in[0].Exit.T) && in[0].Entry.Normal.z == 1,
    "half-infinite interval");
  // Along a cylinder's axis: both caps.
  const auto cylinder = csg::MakeCylinder(Vec3(0, 0, 0), Vec3(0, 0, 2), 1);
  CSG_CHECK(csg::IntersectPrimitive(cylinder, Ray{ Vec3(0.5, 0, -1), Vec3(0, 0, 1) }, in) == 1 &&
      in[0].Entry.Face == 1 && in[0].Exit.Face == 2 && in[0].Entry.T == 1 && in[0].Exit.T == 3,
    "cylinder caps");
  // Through the torus hole along the axis: nothing; across it: two intervals.
  const auto torus = csg::MakeTorus(Vec3(0, 0, 0), Vec3(0, 0, 1), 2, 0.5);
  CSG_CHECK(
    csg::IntersectPrimitive(torus, Ray{ Vec3(0, 0, -5), Vec3(0, 0, 1) }, in) == 0, "torus hole");
  CSG_CHECK(csg::IntersectPrimitive(torus, Ray{ Vec3(-5, 0, 0), Vec3(1, 0, 0) }, in) == 2 &&
      std::fabs(in[0].Entry.T - 2.5) < 1e-12 && std::fabs(in[1].Exit.T - 7.5) < 1e-12,
    "torus across: %g %g", in[0].Entry.T, in[1].Exit.T);
  // From far away the roots stay on the surface to 1e-9 relative.
  for (const double distance : { 1e3, 1e5 })
  {
    const Ray far{ Vec3(-distance, 0.1, 0.2), Vec3(1, 0, 0) };
    const int n = csg::IntersectPrimitive(torus, far, in);
    const double expected = distance - std::sqrt(std::pow(2 + std::sqrt(0.25 - 0.04), 2) - 0.01);
    CSG_CHECK(n == 2 && std::fabs(in[0].Entry.T - expected) < 1e-9 * distance,
      "far torus at %g: %.17g vs %.17g", distance, in[0].Entry.T, expected);
  }
}
}

int main()
{
  std::mt19937_64 rng(3);
  for (int type = 0; type < 6; ++type)
  {
    TestType(rng, static_cast<PrimitiveType>(type));
  }
  TestSpecialCases();
  return csgtest::Finish("TestPrimitiveIntersection");
}
