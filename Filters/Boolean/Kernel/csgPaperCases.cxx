// SPDX-License-Identifier: BSD-3-Clause
// Primitive generators and the benchmark cases of the QuickCSG paper (§8.1, §8.2).
#include "csgPaperCases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace csg
{
namespace
{
using Vec3 = std::array<double, 3>;
constexpr double Pi = 3.14159265358979323846;

Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec3 Normalized(const Vec3& a)
{
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return { a[0] / n, a[1] / n, a[2] / n };
}

/** Uniform doubles in [0, 1) from the top 53 bits of mt19937_64: the standard distributions
 * are implementation-defined, this mapping gives the same cases on every platform. */
class Random
{
public:
  explicit Random(uint64_t seed)
    : Engine(seed)
  {
  }
  double Uniform() { return static_cast<double>(this->Engine() >> 11) * 0x1.0p-53; }
  double Uniform(double low, double high) { return low + (high - low) * this->Uniform(); }
  /** Uniform direction on the unit sphere (Archimedes: z uniform in [-1, 1]). */
  Vec3 Direction()
  {
    const double z = this->Uniform(-1, 1), phi = this->Uniform(0, 2 * Pi);
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    return { s * std::cos(phi), s * std::sin(phi), z };
  }
  /** Uniform rotation (Shoemake's unit quaternion), as a row-major 3x3 matrix. */
  std::array<double, 9> Rotation()
  {
    const double u1 = this->Uniform(), u2 = this->Uniform(0, 2 * Pi), u3 = this->Uniform(0, 2 * Pi);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const double w = a * std::sin(u2), x = a * std::cos(u2), y = b * std::sin(u3),
                 z = b * std::cos(u3);
    return { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
      1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x),
      1 - 2 * (x * x + y * y) };
  }

private:
  std::mt19937_64 Engine;
};

void Rotate(Mesh& mesh, const std::array<double, 9>& m)
{
  for (size_t i = 0; i < mesh.Points.size(); i += 3)
  {
    const double x = mesh.Points[i], y = mesh.Points[i + 1], z = mesh.Points[i + 2];
    mesh.Points[i] = m[0] * x + m[1] * y + m[2] * z;
    mesh.Points[i + 1] = m[3] * x + m[4] * y + m[5] * z;
    mesh.Points[i + 2] = m[6] * x + m[7] * y + m[8] * z;
  }
}

/** T1 at a given resolution: the random draws do not depend on it, so refined versions of
 * the case (§8.3, Figure 15) hold the same tori. */
PaperCase MakeT1(const std::string& name, uint64_t seed, int majorSegments, int minorSegments)
{
  PaperCase c;
  c.Name = name;
  c.Expression = "union(0..24) - union(25..49)";
  Random random(seed);
  for (int i = 0; i < 50; ++i)
  {
    // Tori of size comparable to the box so that each one meets several others.
    const double center[3] = { random.Uniform(-1, 1), random.Uniform(-1, 1),
      random.Uniform(-1, 1) };
    const Vec3 axis = random.Direction();
    const double major = random.Uniform(0.4, 0.8);
    const double minor = major * random.Uniform(0.15, 0.35);
    c.Inputs.push_back(MakeTorus(center, axis.data(), major, minor, majorSegments, minorSegments));
  }
  c.Description = "50 random tori, union of the first 25 minus union of the last 25 (" +
    std::to_string(50 * majorSegments * minorSegments) + " facets)";
  return c;
}

/** T2: tori centred on the sphere's centre, so each centre line is a great circle and every
 * pair of tubes crosses at two antipodal places. Axes are kept apart (as lines, sign
 * ignored) so that the two crossings of a pair stay separate components. */
PaperCase MakeT2(uint64_t seed)
{
  PaperCase c;
  c.Name = "t2";
  c.Description = "50 narrow tori along great circles of a sphere, at least two of them";
  c.Expression = "min2";
  constexpr double major = 1.0, minor = 0.06, minAxisAngle = 0.2;
  Random random(seed);
  std::vector<Vec3> axes;
  while (axes.size() < 50)
  {
    const Vec3 a = random.Direction();
    const bool apart = std::all_of(axes.begin(), axes.end(), [&](const Vec3& b) {
      return std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) < std::cos(minAxisAngle);
    });
    if (apart)
    {
      axes.push_back(a);
    }
  }
  const double center[3] = { 0, 0, 0 };
  for (const Vec3& a : axes)
  {
    c.Inputs.push_back(MakeTorus(center, a.data(), major, minor, 14, 5));
  }
  return c;
}

/** Carve's test 21 (§8.1.1): a 9800-facet sphere minus a translated copy. */
PaperCase MakeSphereSphere()
{
  PaperCase c;
  c.Name = "sphere-sphere";
  c.Description = "sphere minus translated sphere (2 x 9800 facets)";
  c.Expression = "0 - 1";
  const double a[3] = { 0, 0, 0 }, b[3] = { 0.55, 0.3, 0.2 };
  c.Inputs.push_back(MakeUVSphere(a, 1.0, 140, 70));
  c.Inputs.push_back(MakeUVSphere(b, 1.0, 140, 70));
  return c;
}

/** Carve's test 29 (§8.1.1): 30 unit cubes rotated about their common centre. */
PaperCase MakeCubes30(uint64_t seed)
{
  PaperCase c;
  c.Name = "cubes30";
  c.Description = "union of 30 randomly rotated cubes around a common centre";
  c.Expression = "union";
  Random random(seed);
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  for (int i = 0; i < 30; ++i)
  {
    Mesh cube = MakeBox(lo, hi);
    Rotate(cube, random.Rotation());
    c.Inputs.push_back(std::move(cube));
  }
  return c;
}
}

Mesh MakeBox(const double min[3], const double max[3])
{
  Mesh mesh;
  for (int i = 0; i < 8; ++i)
  {
    mesh.AddPoint(i & 1 ? max[0] : min[0], i & 2 ? max[1] : min[1], i & 4 ? max[2] : min[2]);
  }
  // Point i has bit 0 = x, bit 1 = y, bit 2 = z; each loop is counter-clockwise from outside.
  mesh.AddFacet({ 0, 2, 3, 1 }); // z = min
  mesh.AddFacet({ 4, 5, 7, 6 }); // z = max
  mesh.AddFacet({ 0, 1, 5, 4 }); // y = min
  mesh.AddFacet({ 2, 6, 7, 3 }); // y = max
  mesh.AddFacet({ 0, 4, 6, 2 }); // x = min
  mesh.AddFacet({ 1, 3, 7, 5 }); // x = max
  return mesh;
}

Mesh MakeUVSphere(const double center[3], double radius, int slices, int stacks)
{
  Mesh mesh;
  const int64_t north = mesh.AddPoint(center[0], center[1], center[2] + radius);
  for (int k = 1; k < stacks; ++k)
  {
    const double theta = Pi * k / stacks;
    for (int j = 0; j < slices; ++j)
    {
      const double phi = 2 * Pi * j / slices;
      mesh.AddPoint(center[0] + radius * std::sin(theta) * std::cos(phi),
        center[1] + radius * std::sin(theta) * std::sin(phi), center[2] + radius * std::cos(theta));
    }
  }
  const int64_t south = mesh.AddPoint(center[0], center[1], center[2] - radius);
  const auto ring = [&](int k, int j) { return 1 + int64_t(k - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j)
  {
    mesh.AddFacet({ north, ring(1, j), ring(1, j + 1) });
  }
  for (int k = 1; k + 1 < stacks; ++k)
  {
    for (int j = 0; j < slices; ++j)
    {
      mesh.AddFacet({ ring(k, j), ring(k + 1, j), ring(k + 1, j + 1), ring(k, j + 1) });
    }
  }
  for (int j = 0; j < slices; ++j)
  {
    mesh.AddFacet({ ring(stacks - 1, j), south, ring(stacks - 1, j + 1) });
  }
  return mesh;
}

Mesh MakeTorus(const double center[3], const double axis[3], double majorRadius, double minorRadius,
  int majorSegments, int minorSegments)
{
  // Right-handed frame (e1, e2, a); e1 is built from the coordinate axis least aligned with a.
  const Vec3 a = Normalized({ axis[0], axis[1], axis[2] });
  const int least = std::abs(a[0]) <= std::abs(a[1]) && std::abs(a[0]) <= std::abs(a[2])
    ? 0
    : (std::abs(a[1]) <= std::abs(a[2]) ? 1 : 2);
  Vec3 helper{ 0, 0, 0 };
  helper[least] = 1;
  const Vec3 e1 = Normalized(Cross(helper, a));
  const Vec3 e2 = Cross(a, e1);

  Mesh mesh;
  for (int i = 0; i < majorSegments; ++i)
  {
    const double u = 2 * Pi * i / majorSegments;
    for (int j = 0; j < minorSegments; ++j)
    {
      const double v = 2 * Pi * j / minorSegments;
      const double rho = majorRadius + minorRadius * std::cos(v), h = minorRadius * std::sin(v);
      const double cu = rho * std::cos(u), su = rho * std::sin(u);
      mesh.AddPoint(center[0] + cu * e1[0] + su * e2[0] + h * a[0],
        center[1] + cu * e1[1] + su * e2[1] + h * a[1],
        center[2] + cu * e1[2] + su * e2[2] + h * a[2]);
    }
  }
  const auto id = [&](int i, int j) {
    return int64_t(i % majorSegments) * minorSegments + (j % minorSegments);
  };
  // Ordered (u, then v): the normal d/du x d/dv points away from the tube's centre line.
  for (int i = 0; i < majorSegments; ++i)
  {
    for (int j = 0; j < minorSegments; ++j)
    {
      mesh.AddFacet({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return mesh;
}

PaperCase MakePaperCase(const std::string& name, uint64_t seed)
{
  if (name == "t1")
  {
    return MakeT1(name, seed, 40, 20);
  }
  if (name == "t1-100k")
  {
    return MakeT1(name, seed, 63, 32);
  }
  if (name == "t1-1m")
  {
    return MakeT1(name, seed, 200, 100);
  }
  if (name == "t2")
  {
    return MakeT2(seed);
  }
  if (name == "sphere-sphere")
  {
    return MakeSphereSphere();
  }
  if (name == "cubes30")
  {
    return MakeCubes30(seed);
  }
  PaperCase unknown;
  unknown.Name = name;
  return unknown;
}

std::vector<std::string> PaperCaseNames()
{
  return { "t1", "t2", "sphere-sphere", "cubes30", "t1-100k", "t1-1m" };
}
}
