// SPDX-License-Identifier: BSD-3-Clause
#include "csgPrimitiveIntersection.h"

#include "csgMeshLeaf.h"

#include <cmath>
#include <limits>
#include <utility>

namespace csg
{
namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();

/** Object-space crossing; the normal is brought to world space at the end. */
Crossing At(double t, const Vec3& normal, int32_t face)
{
  Crossing c;
  c.T = t;
  c.Normal = normal;
  c.Face = face;
  return c;
}

/** Roots of a t^2 + 2 b t + c in increasing order; false without two distinct roots. */
bool SolveQuadratic(double a, double b, double c, double& t0, double& t1)
{
  const double disc = b * b - a * c;
  if (!(disc > 0) || a == 0)
  {
    return false;
  }
  // The stable pair: no cancellation between -b and the square root.
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1)
  {
    std::swap(t0, t1);
  }
  return true;
}

int IntersectSphere(const Primitive& p, const Vec3& o, const Vec3& d, Interval* out)
{
  // Haines et al., "Precise ray/sphere intersection" (Ray Tracing Gems, ch. 7): the
  // discriminant from the perpendicular offset, exact for rays far from the sphere.
  const Vec3 f = o - p.A;
  const double a = Dot(d, d);
  const double b = -Dot(f, d);
  const Vec3 offset = f + (b / a) * d;
  const double r2 = p.R0 * p.R0;
  const double disc = r2 - Dot(offset, offset);
  if (!(disc > 0))
  {
    return 0;
  }
  const double q = b + std::copysign(std::sqrt(a * disc), b);
  double t0 = (Dot(f, f) - r2) / q;
  double t1 = q / a;
  if (t0 > t1)
  {
    std::swap(t0, t1);
  }
  out->Entry = At(t0, (1.0 / p.R0) * (o + t0 * d - p.A), 0);
  out->Exit = At(t1, (1.0 / p.R0) * (o + t1 * d - p.A), 0);
  return 1;
}

Vec3 BoxNormal(int face)
{
  Vec3 n;
  n[face / 2] = (face & 1) ? 1.0 : -1.0;
  return n;
}

int IntersectBox(const Primitive& p, const Vec3& o, const Vec3& d, Interval* out)
{
  // Slabs: the entry is the latest near plane, the exit the earliest far plane.
  double tIn = -Inf, tOut = Inf;
  int faceIn = 0, faceOut = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (d[i] == 0)
    {
      if (!(p.A[i] < o[i] && o[i] < p.B[i]))
      {
        return 0;
      }
      continue;
    }
    const double tLo = (p.A[i] - o[i]) / d[i];
    const double tHi = (p.B[i] - o[i]) / d[i];
    const bool forward = d[i] > 0;
    const double tNear = forward ? tLo : tHi, tFar = forward ? tHi : tLo;
    if (tNear > tIn)
    {
      tIn = tNear;
      faceIn = 2 * i + (forward ? 0 : 1);
    }
    if (tFar < tOut)
    {
      tOut = tFar;
      faceOut = 2 * i + (forward ? 1 : 0);
    }
  }
  if (!(tIn < tOut))
  {
    return 0;
  }
  out->Entry = At(tIn, BoxNormal(faceIn), faceIn);
  out->Exit = At(tOut, BoxNormal(faceOut), faceOut);
  return 1;
}

/**
 * Capped cylinder and frustum: the slab between the caps intersected with the inside of
 * the infinite (double) cone r(s) = r0 + (r1 - r0) s, s the axis parameter from p0 (0) to
 * p1 (1). Inside the slab the radius is non-negative, so only one nappe can meet it.
 */
int IntersectFrustum(const Primitive& p, const Vec3& o, const Vec3& d, Interval* out)
{
  const Vec3 axis = p.B - p.A;
  const double h2 = Dot(axis, axis);
  const Vec3 w = o - p.A;
  const double sw = Dot(w, axis) / h2, sd = Dot(d, axis) / h2;

  double slabIn = -Inf, slabOut = Inf;
  int capIn = 0, capOut = 0;
  if (sd == 0)
  {
    if (!(sw > 0 && sw < 1))
    {
      return 0;
    }
  }
  else
  {
    const double t0 = -sw / sd, t1 = (1 - sw) / sd;
    slabIn = sd > 0 ? t0 : t1;
    slabOut = sd > 0 ? t1 : t0;
    capIn = sd > 0 ? 1 : 2;
    capOut = sd > 0 ? 2 : 1;
  }

  // Side: |radial(t)|^2 - r(t)^2 = A t^2 + 2 B t + C < 0, both radial and r linear in t.
  const double k = p.R1 - p.R0;
  const Vec3 wp = w - sw * axis, dp = d - sd * axis;
  const double e = p.R0 + k * sw, g = k * sd;
  const double A = Dot(dp, dp) - g * g;
  const double B = Dot(wp, dp) - e * g;
  const double C = Dot(wp, wp) - e * e;
  double sideIn = -Inf, sideOut = Inf;
  double r0, r1;
  if (A == 0)
  {
    if (B != 0)
    {
      (B > 0 ? sideOut : sideIn) = -C / (2 * B);
    }
    else if (!(C < 0))
    {
      return 0; // parallel to the side, outside it
    }
  }
  else if (SolveQuadratic(A, B, C, r0, r1))
  {
    if (A > 0)
    {
      sideIn = r0;
      sideOut = r1;
    }
    else
    {
      // Inside is (-inf, r0) or (r1, inf), one piece per nappe (A < 0 needs sd != 0, so
      // the slab is finite): keep the piece in the slab where the radius is non-negative.
      const double lo0 = slabIn, hi0 = std::min(slabOut, r0);
      const double lo1 = std::max(slabIn, r1), hi1 = slabOut;
      if (lo0 < hi0 && e + g * 0.5 * (lo0 + hi0) >= 0)
      {
        sideOut = r0;
      }
      else if (lo1 < hi1 && e + g * 0.5 * (lo1 + hi1) >= 0)
      {
        sideIn = r1;
      }
      else
      {
        return 0;
      }
    }
  }
  else if (A > 0)
  {
    return 0; // the quadratic is never negative
  }
  // Otherwise A < 0 without real roots: the whole slab is inside the cone.

  const double tIn = std::max(slabIn, sideIn), tOut = std::min(slabOut, sideOut);
  if (!(tIn < tOut))
  {
    return 0;
  }
  const auto sideNormal = [&](double t) {
    const Vec3 radial = Normalized(wp + t * dp);
    return Normalized(radial - (k / std::sqrt(h2)) * Normalized(axis));
  };
  const auto capNormal = [&](int cap) { return (cap == 1 ? -1.0 : 1.0) * Normalized(axis); };
  out->Entry = sideIn > slabIn ? At(tIn, sideNormal(tIn), 0) : At(tIn, capNormal(capIn), capIn);
  out->Exit =
    sideOut < slabOut ? At(tOut, sideNormal(tOut), 0) : At(tOut, capNormal(capOut), capOut);
  return 1;
}

/** Polynomial c[0] + c[1] x + ... + c[n] x^n (Horner). */
double Evaluate(const double* c, int n, double x)
{
  double v = c[n];
  for (int i = n - 1; i >= 0; --i)
  {
    v = v * x + c[i];
  }
  return v;
}

/** Root of the polynomial in [a, b] where it changes sign: Newton kept inside a bisection bracket.
 */
double BracketedRoot(const double* c, const double* dc, int n, double a, double b)
{
  const double fa = Evaluate(c, n, a);
  double x = 0.5 * (a + b);
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    const double fx = Evaluate(c, n, x);
    if (fx == 0)
    {
      return x;
    }
    ((fx > 0) == (fa > 0) ? a : b) = x;
    const double slope = Evaluate(dc, n - 1, x);
    double next = slope != 0 ? x - fx / slope : 0.5 * (a + b);
    if (!(next > a && next < b))
    {
      next = 0.5 * (a + b);
    }
    if (next == x || b - a <= 4 * std::numeric_limits<double>::epsilon() * std::fabs(x))
    {
      return next;
    }
    x = next;
  }
  return x;
}

/**
 * Sign-changing roots of a quartic in [lo, hi], increasing. Yuksel's scheme ("High-
 * performance polynomial root finding for graphics", HPG 2022): the roots of each
 * derivative split [lo, hi] into monotone pieces of the next, so every piece holds at most
 * one root and a bracketed Newton finds it. Iterative over the degree, no closed forms.
 */
int QuarticRoots(const double c4[5], double lo, double hi, double roots[4])
{
  // derivative[k] holds the k-th derivative's coefficients (degree 4 - k).
  double derivative[4][5];
  for (int i = 0; i <= 4; ++i)
  {
    derivative[0][i] = c4[i];
  }
  for (int k = 1; k < 4; ++k)
  {
    for (int i = 0; i <= 4 - k; ++i)
    {
      derivative[k][i] = (i + 1) * derivative[k - 1][i + 1];
    }
  }
  // The third derivative is linear: its root splits [lo, hi] for the second, and so on.
  double split[5];
  int count = 0;
  const double linearRoot = -derivative[3][0] / derivative[3][1];
  if (linearRoot > lo && linearRoot < hi)
  {
    split[count++] = linearRoot;
  }
  for (int k = 2; k >= 0; --k)
  {
    const double* c = derivative[k];
    const int n = 4 - k;
    double found[4];
    int nFound = 0;
    double a = lo;
    double fa = Evaluate(c, n, a);
    for (int piece = 0; piece <= count; ++piece)
    {
      const double b = piece < count ? split[piece] : hi;
      const double fb = Evaluate(c, n, b);
      if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0))
      {
        found[nFound++] = BracketedRoot(c, derivative[k + 1], n, a, b);
      }
      a = b;
      fa = fb;
    }
    count = nFound;
    for (int i = 0; i < count; ++i)
    {
      split[i] = found[i];
    }
  }
  for (int i = 0; i < count; ++i)
  {
    roots[i] = split[i];
  }
  return count;
}

int IntersectTorus(const Primitive& p, const Vec3& o, const Vec3& d, Interval* out)
{
  // Centred, unit-direction coordinates scaled by the bounding sphere radius, the
  // parameter u measured from the ray point closest to the centre: well-conditioned
  // coefficients wherever the ray starts. The sphere is 1% larger than R + r because the
  // outer equator lies on that sphere: the chord ends must be strictly outside the torus.
  const Vec3 axis = Normalized(p.B);
  const double scale = 1.01 * (p.R0 + p.R1);
  const double dLength = Norm(d);
  const Vec3 dn = (1.0 / dLength) * d;
  const Vec3 f = (1.0 / scale) * (o - p.A);
  const double uClosest = -Dot(f, dn);
  const Vec3 pc = f + uClosest * dn;
  const double pc2 = Dot(pc, pc);
  if (!(pc2 < 1))
  {
    return 0;
  }
  const double half = std::sqrt(1 - pc2);
  const double R = p.R0 / scale, r = p.R1 / scale;

  // (|x|^2 + R^2 - r^2)^2 - 4 R^2 |x_perp|^2 with x = pc + u dn, x_perp off the axis.
  const double b = Dot(pc, dn);
  const double g0 = pc2 + R * R - r * r;
  const double pa = Dot(pc, axis), da = Dot(dn, axis);
  const double alpha = 1 - da * da, beta = b - pa * da, gamma = pc2 - pa * pa;
  const double c[5] = { g0 * g0 - 4 * R * R * gamma, 4 * b * g0 - 8 * R * R * beta,
    4 * b * b + 2 * g0 - 4 * R * R * alpha, 4 * b, 1 };
  double roots[4];
  const int n = QuarticRoots(c, -half, half, roots);

  // Outside at both ends of the chord, so the roots alternate entry, exit.
  const auto crossing = [&](double u) {
    const double t = (uClosest + u) * scale / dLength;
    const Vec3 q = o + t * d - p.A;
    const Vec3 radial = q - Dot(q, axis) * axis;
    return At(t, Normalized(q - p.R0 * Normalized(radial)), 0);
  };
  int intervals = 0;
  for (int i = 0; i + 1 < n; i += 2)
  {
    out[intervals].Entry = crossing(roots[i]);
    out[intervals].Exit = crossing(roots[i + 1]);
    ++intervals;
  }
  return intervals;
}

int IntersectHalfspace(const Primitive& p, const Vec3& o, const Vec3& d, Interval* out)
{
  const double f = Dot(o - p.A, p.B), fd = Dot(d, p.B);
  const Vec3 n = Normalized(p.B);
  if (fd == 0)
  {
    if (!(f < 0))
    {
      return 0;
    }
    out->Entry = At(-Inf, Vec3(), 0);
    out->Exit = At(Inf, Vec3(), 0);
    return 1;
  }
  const double t = -f / fd;
  out->Entry = fd < 0 ? At(t, n, 0) : At(-Inf, Vec3(), 0);
  out->Exit = fd < 0 ? At(Inf, Vec3(), 0) : At(t, n, 0);
  return 1;
}
}

int IntersectPrimitive(
  const Primitive& primitive, const Ray& ray, Interval out[MaxPrimitiveIntervals])
{
  const Vec3 o =
    primitive.HasTransform ? TransformPoint(primitive.Inverse, ray.Origin) : ray.Origin;
  const Vec3 d =
    primitive.HasTransform ? TransformVector(primitive.Inverse, ray.Direction) : ray.Direction;
  int n = 0;
  switch (primitive.Type)
  {
    case PrimitiveType::Sphere:
      n = IntersectSphere(primitive, o, d, out);
      break;
    case PrimitiveType::Box:
      n = IntersectBox(primitive, o, d, out);
      break;
    case PrimitiveType::Cylinder:
    case PrimitiveType::Cone:
      n = IntersectFrustum(primitive, o, d, out);
      break;
    case PrimitiveType::Torus:
      n = IntersectTorus(primitive, o, d, out);
      break;
    case PrimitiveType::Halfspace:
      n = IntersectHalfspace(primitive, o, d, out);
      break;
    case PrimitiveType::Mesh:
      break; // FirstCrossing
  }
  if (primitive.HasTransform)
  {
    for (int i = 0; i < n; ++i)
    {
      for (Crossing* c : { &out[i].Entry, &out[i].Exit })
      {
        c->Normal = Normalized(TransformNormal(primitive.Inverse, c->Normal));
      }
    }
  }
  return n;
}

bool FirstCrossing(
  const Primitive& primitive, const Ray& ray, double tMin, Crossing& crossing, bool& enter)
{
  if (primitive.Type != PrimitiveType::Mesh)
  {
    Interval intervals[MaxPrimitiveIntervals];
    const int n = IntersectPrimitive(primitive, ray, intervals);
    for (int i = 0; i < n; ++i)
    {
      enter = intervals[i].Entry.T > tMin;
      if (enter || intervals[i].Exit.T > tMin)
      {
        crossing = enter ? intervals[i].Entry : intervals[i].Exit;
        return true;
      }
    }
    return false;
  }
  const Vec3 o =
    primitive.HasTransform ? TransformPoint(primitive.Inverse, ray.Origin) : ray.Origin;
  const Vec3 d =
    primitive.HasTransform ? TransformVector(primitive.Inverse, ray.Direction) : ray.Direction;
  MeshLeaf::Crossing c;
  if (!primitive.Mesh->FirstCrossing(o, d, tMin, c))
  {
    return false;
  }
  crossing.T = c.T;
  crossing.Normal =
    primitive.HasTransform ? Normalized(TransformNormal(primitive.Inverse, c.Normal)) : c.Normal;
  crossing.Face = c.Facet;
  enter = c.Enter;
  return true;
}
}
