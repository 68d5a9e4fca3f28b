// SPDX-License-Identifier: BSD-3-Clause
// The primitives of csgScene.h: construction, checks, membership and bounds.
#include "csgScene.h"

#include "csgMeshLeaf.h"

#include <cmath>
#include <limits>

namespace csg
{
namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();

bool Finite(const Vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/** Bounds of an object-space box through an affine map: centre and half extents. */
Box TransformBox(const double m[12], const Box& box)
{
  const Vec3 c = TransformPoint(m, box.Center());
  const Vec3 e = 0.5 * (box.hi - box.lo);
  Box out;
  for (int i = 0; i < 3; ++i)
  {
    const double extent =
      std::fabs(m[4 * i]) * e.x + std::fabs(m[4 * i + 1]) * e.y + std::fabs(m[4 * i + 2]) * e.z;
    out.lo[i] = c[i] - extent;
    out.hi[i] = c[i] + extent;
  }
  return out;
}

/** Exact bounds of a disc of radius r at p perpendicular to the unit axis u. */
Box DiscBounds(const Vec3& p, const Vec3& u, double r)
{
  Box box;
  for (int i = 0; i < 3; ++i)
  {
    const double extent = r * std::sqrt(std::max(0.0, 1.0 - u[i] * u[i]));
    box.lo[i] = p[i] - extent;
    box.hi[i] = p[i] + extent;
  }
  return box;
}

Box ObjectBounds(const Primitive& prim)
{
  Box box;
  switch (prim.Type)
  {
    case PrimitiveType::Sphere:
      box.lo = prim.A - Vec3(prim.R0, prim.R0, prim.R0);
      box.hi = prim.A + Vec3(prim.R0, prim.R0, prim.R0);
      break;
    case PrimitiveType::Box:
      box.lo = prim.A;
      box.hi = prim.B;
      break;
    case PrimitiveType::Cylinder:
    case PrimitiveType::Cone:
    {
      const Vec3 u = Normalized(prim.B - prim.A);
      box = DiscBounds(prim.A, u, prim.R0);
      box.Add(DiscBounds(prim.B, u, prim.R1));
      break;
    }
    case PrimitiveType::Torus:
      box = DiscBounds(prim.A, Normalized(prim.B), prim.R0);
      box.lo = box.lo - Vec3(prim.R1, prim.R1, prim.R1);
      box.hi = box.hi + Vec3(prim.R1, prim.R1, prim.R1);
      break;
    case PrimitiveType::Halfspace:
      break; // handled in world space by PrimitiveBounds
    case PrimitiveType::Mesh:
      box = prim.Mesh->Bounds();
      break;
  }
  return box;
}

/** Strictly between the caps (axis parameter s in (0, 1)) and inside the radius at s. */
bool FrustumContains(const Primitive& prim, const Vec3& q)
{
  const Vec3 axis = prim.B - prim.A;
  const Vec3 w = q - prim.A;
  const double s = Dot(w, axis) / Dot(axis, axis);
  if (!(s > 0 && s < 1))
  {
    return false;
  }
  const Vec3 radial = w - s * axis;
  const double r = prim.R0 + s * (prim.R1 - prim.R0);
  return Dot(radial, radial) < r * r;
}
}

const char* PrimitiveTypeName(PrimitiveType type)
{
  switch (type)
  {
    case PrimitiveType::Sphere:
      return "sphere";
    case PrimitiveType::Box:
      return "box";
    case PrimitiveType::Cylinder:
      return "cylinder";
    case PrimitiveType::Cone:
      return "cone";
    case PrimitiveType::Torus:
      return "torus";
    case PrimitiveType::Halfspace:
      return "halfspace";
    case PrimitiveType::Mesh:
      return "mesh";
  }
  return "";
}

Primitive MakeSphere(const Vec3& center, double radius)
{
  Primitive p;
  p.Type = PrimitiveType::Sphere;
  p.A = center;
  p.R0 = radius;
  return p;
}

Primitive MakeBox(const Vec3& min, const Vec3& max)
{
  Primitive p;
  p.Type = PrimitiveType::Box;
  p.A = min;
  p.B = max;
  return p;
}

Primitive MakeCylinder(const Vec3& p0, const Vec3& p1, double radius)
{
  Primitive p = MakeCone(p0, p1, radius, radius);
  p.Type = PrimitiveType::Cylinder;
  return p;
}

Primitive MakeCone(const Vec3& p0, const Vec3& p1, double r0, double r1)
{
  Primitive p;
  p.Type = PrimitiveType::Cone;
  p.A = p0;
  p.B = p1;
  p.R0 = r0;
  p.R1 = r1;
  return p;
}

Primitive MakeTorus(const Vec3& center, const Vec3& axis, double major, double minor)
{
  Primitive p;
  p.Type = PrimitiveType::Torus;
  p.A = center;
  p.B = axis;
  p.R0 = major;
  p.R1 = minor;
  return p;
}

Primitive MakeHalfspace(const Vec3& point, const Vec3& normal)
{
  Primitive p;
  p.Type = PrimitiveType::Halfspace;
  p.A = point;
  p.B = normal;
  return p;
}

Primitive MakeMesh(std::shared_ptr<const MeshLeaf> mesh)
{
  Primitive p;
  p.Type = PrimitiveType::Mesh;
  p.Mesh = std::move(mesh);
  return p;
}

Vec3 TransformPoint(const double m[12], const Vec3& p)
{
  return { m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
    m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11] };
}

Vec3 TransformVector(const double m[12], const Vec3& v)
{
  return { m[0] * v.x + m[1] * v.y + m[2] * v.z, m[4] * v.x + m[5] * v.y + m[6] * v.z,
    m[8] * v.x + m[9] * v.y + m[10] * v.z };
}

Vec3 TransformNormal(const double inverse[12], const Vec3& n)
{
  const double* m = inverse;
  return { m[0] * n.x + m[4] * n.y + m[8] * n.z, m[1] * n.x + m[5] * n.y + m[9] * n.z,
    m[2] * n.x + m[6] * n.y + m[10] * n.z };
}

bool SetTransform(Primitive& primitive, const double matrix[16])
{
  for (int i = 0; i < 16; ++i)
  {
    if (!std::isfinite(matrix[i]))
    {
      return false;
    }
  }
  if (matrix[12] != 0 || matrix[13] != 0 || matrix[14] != 0 || matrix[15] != 1)
  {
    return false;
  }
  const double* m = matrix;
  const Vec3 r0(m[0], m[1], m[2]), r1(m[4], m[5], m[6]), r2(m[8], m[9], m[10]);
  const Vec3 c0 = Cross(r1, r2), c1 = Cross(r2, r0), c2 = Cross(r0, r1);
  const double det = Dot(r0, c0);
  // Relative to the row lengths, so that uniformly tiny or huge scales stay accepted.
  if (!(std::fabs(det) > 1e-12 * Norm(r0) * Norm(r1) * Norm(r2)))
  {
    return false;
  }
  // The inverse of the linear part is the adjugate (columns c0 c1 c2) over det.
  double inv[12];
  for (int i = 0; i < 3; ++i)
  {
    inv[4 * i + 0] = c0[i] / det;
    inv[4 * i + 1] = c1[i] / det;
    inv[4 * i + 2] = c2[i] / det;
  }
  const Vec3 t = TransformVector(inv, Vec3(m[3], m[7], m[11]));
  inv[3] = -t.x;
  inv[7] = -t.y;
  inv[11] = -t.z;
  for (int i = 0; i < 12; ++i)
  {
    primitive.Transform[i] = matrix[i];
    primitive.Inverse[i] = inv[i];
  }
  primitive.HasTransform = true;
  return true;
}

std::string CheckPrimitive(const Primitive& p)
{
  const bool radii = std::isfinite(p.R0) && std::isfinite(p.R1);
  switch (p.Type)
  {
    case PrimitiveType::Sphere:
      if (!Finite(p.A))
        return "center: not finite";
      if (!(std::isfinite(p.R0) && p.R0 > 0))
        return "radius: must be a positive finite number";
      break;
    case PrimitiveType::Box:
      if (!Finite(p.A))
        return "min: not finite";
      if (!Finite(p.B))
        return "max: not finite";
      if (!(p.A.x < p.B.x && p.A.y < p.B.y && p.A.z < p.B.z))
        return "max: must exceed min in every coordinate";
      break;
    case PrimitiveType::Cylinder:
    case PrimitiveType::Cone:
      if (!Finite(p.A))
        return "p0: not finite";
      if (!Finite(p.B))
        return "p1: not finite";
      if (!(Norm(p.B - p.A) > 0))
        return "p1: must differ from p0";
      if (p.Type == PrimitiveType::Cylinder && !(radii && p.R0 > 0))
        return "radius: must be a positive finite number";
      if (!(radii && p.R0 >= 0 && p.R1 >= 0 && p.R0 + p.R1 > 0))
        return "r0: r0 and r1 must be finite, non-negative and not both zero";
      break;
    case PrimitiveType::Torus:
      if (!Finite(p.A))
        return "center: not finite";
      if (!(Finite(p.B) && Norm(p.B) > 0))
        return "axis: must be a finite non-zero vector";
      // A minor radius reaching the axis would make the surface self-intersect.
      if (!(radii && p.R1 > 0 && p.R1 < p.R0))
        return "minor: must satisfy 0 < minor < major";
      break;
    case PrimitiveType::Halfspace:
      if (!Finite(p.A))
        return "point: not finite";
      if (!(Finite(p.B) && Norm(p.B) > 0))
        return "normal: must be a finite non-zero vector";
      break;
    case PrimitiveType::Mesh:
      if (!p.Mesh)
        return "mesh: missing"; // MeshLeaf::Make checked the rest
      break;
  }
  return {};
}

bool PrimitiveContains(const Primitive& prim, const Vec3& p)
{
  const Vec3 q = prim.HasTransform ? TransformPoint(prim.Inverse, p) : p;
  switch (prim.Type)
  {
    case PrimitiveType::Sphere:
    {
      const Vec3 d = q - prim.A;
      return Dot(d, d) < prim.R0 * prim.R0;
    }
    case PrimitiveType::Box:
      return prim.A.x < q.x && q.x < prim.B.x && prim.A.y < q.y && q.y < prim.B.y &&
        prim.A.z < q.z && q.z < prim.B.z;
    case PrimitiveType::Cylinder:
    case PrimitiveType::Cone:
      return FrustumContains(prim, q);
    case PrimitiveType::Torus:
    {
      const Vec3 u = Normalized(prim.B);
      const Vec3 d = q - prim.A;
      const double h = Dot(d, u);
      const double rho = Norm(d - h * u) - prim.R0;
      return rho * rho + h * h < prim.R1 * prim.R1;
    }
    case PrimitiveType::Halfspace:
      return Dot(q - prim.A, prim.B) < 0;
    case PrimitiveType::Mesh:
      return prim.Mesh->Contains(q);
  }
  return false;
}

Box PrimitiveBounds(const Primitive& prim)
{
  if (prim.Type == PrimitiveType::Halfspace)
  {
    // Bounded on one side only when the world normal is axis-aligned.
    const Vec3 point = prim.HasTransform ? TransformPoint(prim.Transform, prim.A) : prim.A;
    const Vec3 n = prim.HasTransform ? TransformNormal(prim.Inverse, prim.B) : prim.B;
    Box box;
    box.lo = Vec3(-Inf, -Inf, -Inf);
    box.hi = Vec3(Inf, Inf, Inf);
    for (int i = 0; i < 3; ++i)
    {
      if (n[(i + 1) % 3] == 0 && n[(i + 2) % 3] == 0)
      {
        (n[i] > 0 ? box.hi[i] : box.lo[i]) = point[i];
      }
    }
    return box;
  }
  if (prim.Type == PrimitiveType::Sphere && prim.HasTransform)
  {
    // Exact for the ellipsoid: the half extent along axis i is r times row i's length.
    const double* m = prim.Transform;
    const Vec3 c = TransformPoint(m, prim.A);
    Box box;
    for (int i = 0; i < 3; ++i)
    {
      const double e = prim.R0 * Norm(Vec3(m[4 * i], m[4 * i + 1], m[4 * i + 2]));
      box.lo[i] = c[i] - e;
      box.hi[i] = c[i] + e;
    }
    return box;
  }
  if (prim.Type == PrimitiveType::Mesh && prim.HasTransform)
  {
    // Tight: the box of the transformed points, not the transformed box.
    const std::vector<double>& points = prim.Mesh->Polygons().Points;
    Box box;
    for (size_t i = 0; i < points.size(); i += 3)
    {
      box.Add(TransformPoint(prim.Transform, Vec3(&points[i])));
    }
    return box;
  }
  const Box box = ObjectBounds(prim);
  return prim.HasTransform ? TransformBox(prim.Transform, box) : box;
}
}
