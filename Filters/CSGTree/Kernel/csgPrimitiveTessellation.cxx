// SPDX-License-Identifier: BSD-3-Clause
#include "csgPrimitiveTessellation.h"

#include "csgMeshLeaf.h"

#include <algorithm>
#include <cmath>

namespace csg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/** Two unit vectors completing unit `w` to a right-handed frame (u, v, w); along z, u is +x,
 * so that circles start on +x as OpenSCAD's do (their rotation shows in every boolean). */
void Frame(const Vec3& w, Vec3& u, Vec3& v)
{
  const Vec3 helper = std::fabs(w.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  u = w.x == 0 && w.y == 0 ? Vec3(1, 0, 0) : Normalized(Cross(helper, w));
  v = Cross(w, u);
}

/** Appends facets with their face id. */
struct Builder
{
  Mesh M;
  std::vector<int32_t>& FaceIds;
  explicit Builder(std::vector<int32_t>& faceIds)
    : FaceIds(faceIds)
  {
    FaceIds.clear();
  }
  int64_t Point(const Vec3& p) { return M.AddPoint(p.x, p.y, p.z); }
  void Facet(std::initializer_list<int64_t> ids, int32_t face)
  {
    M.AddFacet(ids);
    FaceIds.push_back(face);
  }
  template <class It>
  void Facet(It first, It last, int32_t face)
  {
    M.AddFacet(first, last);
    FaceIds.push_back(face);
  }
};

void BoxFacets(Builder& b, const Vec3& lo, const Vec3& hi)
{
  int64_t c[8];
  for (int k = 0; k < 8; ++k)
  {
    c[k] = b.Point(Vec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z));
  }
  b.Facet({ c[0], c[4], c[6], c[2] }, 0); // -x
  b.Facet({ c[1], c[3], c[7], c[5] }, 1); // +x
  b.Facet({ c[0], c[1], c[5], c[4] }, 2); // -y
  b.Facet({ c[2], c[6], c[7], c[3] }, 3); // +y
  b.Facet({ c[0], c[2], c[3], c[1] }, 4); // -z
  b.Facet({ c[4], c[5], c[7], c[6] }, 5); // +z
}

/** Frustum from p0 (radius r0) to p1 (radius r1); a zero radius is an apex. */
void FrustumFacets(Builder& b, const Vec3& p0, const Vec3& p1, double r0, double r1, int n)
{
  const Vec3 w = Normalized(p1 - p0);
  Vec3 u, v;
  Frame(w, u, v);
  std::vector<int64_t> ring[2];
  const Vec3 centers[2] = { p0, p1 };
  const double radii[2] = { r0, r1 };
  for (int end = 0; end < 2; ++end)
  {
    if (radii[end] <= 0)
    {
      ring[end].assign(1, b.Point(centers[end]));
      continue;
    }
    for (int k = 0; k < n; ++k)
    {
      const double a = 2 * Pi * k / n;
      ring[end].push_back(b.Point(centers[end] + radii[end] * (std::cos(a) * u + std::sin(a) * v)));
    }
  }
  auto at = [&](int end, int k) { return ring[end][ring[end].size() == 1 ? 0 : k % n]; };
  for (int k = 0; k < n; ++k)
  {
    // Side facets turn counter-clockwise seen from outside: around at p0, then back at p1.
    if (ring[0].size() == 1)
    {
      b.Facet({ at(0, k), at(1, k + 1), at(1, k) }, 0);
    }
    else if (ring[1].size() == 1)
    {
      b.Facet({ at(0, k), at(0, k + 1), at(1, k) }, 0);
    }
    else
    {
      b.Facet({ at(0, k), at(0, k + 1), at(1, k + 1), at(1, k) }, 0);
    }
  }
  if (ring[0].size() > 1)
  {
    b.Facet(ring[0].rbegin(), ring[0].rend(), 1); // seen from below: clockwise around w
  }
  if (ring[1].size() > 1)
  {
    b.Facet(ring[1].begin(), ring[1].end(), 2);
  }
}

void SphereFacets(Builder& b, const Vec3& center, double r, int fragments)
{
  const int rings = (fragments + 1) / 2;
  std::vector<std::vector<int64_t>> ids(rings);
  for (int i = 0; i < rings; ++i)
  {
    const double phi = Pi * (i + 0.5) / rings;
    for (int k = 0; k < fragments; ++k)
    {
      const double a = 2 * Pi * k / fragments;
      ids[i].push_back(b.Point(center +
        Vec3(r * std::sin(phi) * std::cos(a), r * std::sin(phi) * std::sin(a), r * std::cos(phi))));
    }
  }
  b.Facet(ids[0].begin(), ids[0].end(), 0); // polar cap at +z, counter-clockwise seen from above
  for (int i = 0; i + 1 < rings; ++i)
  {
    for (int k = 0; k < fragments; ++k)
    {
      const int n = (k + 1) % fragments;
      b.Facet({ ids[i][k], ids[i + 1][k], ids[i + 1][n], ids[i][n] }, 0);
    }
  }
  b.Facet(ids[rings - 1].rbegin(), ids[rings - 1].rend(), 0);
}

void TorusFacets(Builder& b, const Vec3& center, const Vec3& axis, double major, double minor,
  int majorSegments, int minorSegments)
{
  const Vec3 w = Normalized(axis);
  Vec3 u, v;
  Frame(w, u, v);
  std::vector<int64_t> ids(static_cast<size_t>(majorSegments) * minorSegments);
  for (int i = 0; i < majorSegments; ++i)
  {
    const double a = 2 * Pi * i / majorSegments;
    const Vec3 radial = std::cos(a) * u + std::sin(a) * v;
    for (int j = 0; j < minorSegments; ++j)
    {
      const double c = 2 * Pi * j / minorSegments;
      ids[i * minorSegments + j] =
        b.Point(center + (major + minor * std::cos(c)) * radial + (minor * std::sin(c)) * w);
    }
  }
  for (int i = 0; i < majorSegments; ++i)
  {
    const int i1 = (i + 1) % majorSegments;
    for (int j = 0; j < minorSegments; ++j)
    {
      const int j1 = (j + 1) % minorSegments;
      b.Facet({ ids[i * minorSegments + j], ids[i1 * minorSegments + j],
                ids[i1 * minorSegments + j1], ids[i * minorSegments + j1] },
        0);
    }
  }
}

/** The halfspace's part of a box well around `bounds`, built in the plane's frame. */
void HalfspaceFacets(Builder& b, const Vec3& point, const Vec3& normal, const Box& bounds)
{
  const Vec3 n = Normalized(normal);
  Vec3 u, v;
  Frame(n, u, v);
  const Vec3 c = bounds.Empty() ? point : bounds.Center();
  const double size = 2 * (bounds.Empty() ? 1.0 : bounds.Diagonal()) + 2 * Norm(c - point) + 1;
  const Vec3 o = c - Dot(c - point, n) * n; // the centre's projection on the plane
  int64_t k[8];
  for (int i = 0; i < 8; ++i)
  {
    k[i] = b.Point(
      o + (i & 1 ? size : -size) * u + (i & 2 ? size : -size) * v + (i & 4 ? 0.0 : -size) * n);
  }
  // A box in the (u, v, n) frame, right-handed like (x, y, z), with its +n face on the plane.
  b.Facet({ k[0], k[4], k[6], k[2] }, 0);
  b.Facet({ k[1], k[3], k[7], k[5] }, 0);
  b.Facet({ k[0], k[1], k[5], k[4] }, 0);
  b.Facet({ k[2], k[6], k[7], k[3] }, 0);
  b.Facet({ k[0], k[2], k[3], k[1] }, 0);
  b.Facet({ k[4], k[5], k[7], k[6] }, 0);
}
}

int CircleSegments(double radius, const TessellationOptions& o)
{
  if (o.OpenSCADFragments)
  {
    if (radius < OpenSCADGridFine || !std::isfinite(o.Fn)) // and OpenSCAD's guard
    {
      return 3;
    }
    if (o.Fn > 0)
    {
      return std::max(3, static_cast<int>(o.Fn));
    }
    // OpenSCAD raises $fa and $fs to 0.01 at the least.
    const double fa = std::max(o.Fa, 0.01), fs = std::max(o.Fs, 0.01);
    return static_cast<int>(std::ceil(std::max(std::min(360.0 / fa, radius * 2 * Pi / fs), 5.0)));
  }
  if (o.ChordTolerance > 0 && radius > o.ChordTolerance)
  {
    const double step = 2 * std::acos(1 - o.ChordTolerance / radius);
    return std::min(4096, std::max(3, static_cast<int>(std::ceil(2 * Pi / step))));
  }
  return std::max(3, o.Resolution);
}

Mesh TessellatePrimitive(const Primitive& p, const TessellationOptions& options, const Box& bounds,
  std::vector<int32_t>& faceIds)
{
  Builder b(faceIds);
  // Curved primitives are sized by their world-space radius where a transform scales them;
  // OpenSCAD's rule takes the radius as written, before the enclosing multmatrix.
  double scale = 1;
  if (p.HasTransform && !options.OpenSCADFragments)
  {
    const double* m = p.Transform;
    scale = std::cbrt(std::fabs(m[0] * (m[5] * m[10] - m[6] * m[9]) -
      m[1] * (m[4] * m[10] - m[6] * m[8]) + m[2] * (m[4] * m[9] - m[5] * m[8])));
  }
  switch (p.Type)
  {
    case PrimitiveType::Sphere:
      SphereFacets(b, p.A, p.R0, CircleSegments(scale * p.R0, options));
      break;
    case PrimitiveType::Box:
      BoxFacets(b, p.A, p.B);
      break;
    case PrimitiveType::Cylinder:
    case PrimitiveType::Cone:
      FrustumFacets(b, p.A, p.B, p.R0, p.R1, CircleSegments(scale * std::max(p.R0, p.R1), options));
      break;
    case PrimitiveType::Torus:
      TorusFacets(b, p.A, p.B, p.R0, p.R1, CircleSegments(scale * (p.R0 + p.R1), options),
        CircleSegments(scale * p.R1, options));
      break;
    case PrimitiveType::Halfspace:
      // Built in world space: the box must surround the scene after the transform.
      HalfspaceFacets(b, p.HasTransform ? TransformPoint(p.Transform, p.A) : p.A,
        p.HasTransform ? TransformNormal(p.Inverse, p.B) : p.B, bounds);
      return std::move(b.M);
    case PrimitiveType::Mesh:
      b.M = p.Mesh->Polygons();
      for (int32_t f = 0; f < b.M.GetNumberOfFacets(); ++f)
      {
        faceIds.push_back(f);
      }
      break;
  }
  if (p.HasTransform)
  {
    for (int64_t k = 0; k < b.M.GetNumberOfPoints(); ++k)
    {
      const Vec3 q = TransformPoint(p.Transform, Vec3(&b.M.Points[3 * k]));
      b.M.Points[3 * k] = q.x;
      b.M.Points[3 * k + 1] = q.y;
      b.M.Points[3 * k + 2] = q.z;
    }
    const double* m = p.Transform;
    const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
      m[2] * (m[4] * m[9] - m[5] * m[8]);
    if (det < 0) // a mirror turns the facets inside out
    {
      for (int64_t f = 0; f < b.M.GetNumberOfFacets(); ++f)
      {
        std::reverse(b.M.FacetVertices.begin() + b.M.FacetOffsets[f],
          b.M.FacetVertices.begin() + b.M.FacetOffsets[f + 1]);
      }
    }
  }
  return std::move(b.M);
}
}
