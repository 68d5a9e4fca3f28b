// SPDX-License-Identifier: BSD-3-Clause
// Ray-primitive intervals: the single-precision twin of csgPrimitiveIntersection.cxx, same
// cases in the same order. vtkOpenGLCSGMapper inserts it at the //VTK::CSGPrimitives::Dec
// tag of vtkCSGTraversalFS.glsl; primitives are the texel records of csgGpuLayout.h.

const float CSG_INF = 1.0e30; // GpuInfinity in csgGpuLayout.h

const int CSG_SPHERE = 0;
const int CSG_BOX = 1;
const int CSG_CYLINDER = 2;
const int CSG_CONE = 3;
const int CSG_TORUS = 4;
const int CSG_HALFSPACE = 5;
const int CSG_PRIMITIVE_TEXELS = 7;

uniform samplerBuffer csgPrimitives;

struct CsgCrossing
{
  float t;
  vec3 normal;
  int face;
};

struct CsgInterval
{
  CsgCrossing entry;
  CsgCrossing exit;
};

// Zero stays zero: the crossings of a halfspace at infinity have no normal.
vec3 csgNormalized(vec3 v)
{
  float n = length(v);
  return n > 0.0 ? v / n : v;
}

CsgCrossing csgAt(float t, vec3 normal, int face)
{
  return CsgCrossing(t, normal, face);
}

// Roots of a t^2 + 2 b t + c in increasing order; false without two distinct roots.
bool csgSolveQuadratic(float a, float b, float c, out float t0, out float t1)
{
  float disc = b * b - a * c;
  t0 = 0.0;
  t1 = 0.0;
  if (!(disc > 0.0) || a == 0.0)
  {
    return false;
  }
  float q = -(b + (b < 0.0 ? -sqrt(disc) : sqrt(disc)));
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1)
  {
    float s = t0;
    t0 = t1;
    t1 = s;
  }
  return true;
}

int csgIntersectSphere(vec3 A, float R0, vec3 o, vec3 d, out CsgInterval iv)
{
  // Haines et al.: the discriminant from the perpendicular offset.
  vec3 f = o - A;
  float a = dot(d, d);
  float b = -dot(f, d);
  vec3 offset = f + (b / a) * d;
  float r2 = R0 * R0;
  float disc = r2 - dot(offset, offset);
  iv = CsgInterval(csgAt(0.0, vec3(0.0), 0), csgAt(0.0, vec3(0.0), 0));
  if (!(disc > 0.0))
  {
    return 0;
  }
  float q = b + (b < 0.0 ? -sqrt(a * disc) : sqrt(a * disc));
  float t0 = (dot(f, f) - r2) / q;
  float t1 = q / a;
  if (t0 > t1)
  {
    float s = t0;
    t0 = t1;
    t1 = s;
  }
  iv.entry = csgAt(t0, (1.0 / R0) * (o + t0 * d - A), 0);
  iv.exit = csgAt(t1, (1.0 / R0) * (o + t1 * d - A), 0);
  return 1;
}

vec3 csgBoxNormal(int face)
{
  vec3 n = vec3(0.0);
  n[face / 2] = (face - 2 * (face / 2)) == 1 ? 1.0 : -1.0;
  return n;
}

// One slab of csgIntersectBox along axis i (o, d: the ray's components): the entry is the
// latest near plane, the exit the earliest far plane; false where the ray parallel to the
// slab is outside it.
bool csgBoxSlab(int i, float lo, float hi, float o, float d, inout float tIn, inout float tOut,
  inout int faceIn, inout int faceOut)
{
  if (d == 0.0)
  {
    return lo < o && o < hi;
  }
  float tLo = (lo - o) / d;
  float tHi = (hi - o) / d;
  bool forward = d > 0.0;
  float tNear = forward ? tLo : tHi, tFar = forward ? tHi : tLo;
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
  return true;
}

// Slabs, the axes spelled out: a traversal step iterates no loop (csgEnterBox).
int csgIntersectBox(vec3 lo, vec3 hi, vec3 o, vec3 d, out CsgInterval iv)
{
  float tIn = -CSG_INF, tOut = CSG_INF;
  int faceIn = 0, faceOut = 0;
  iv = CsgInterval(csgAt(0.0, vec3(0.0), 0), csgAt(0.0, vec3(0.0), 0));
  if (!(csgBoxSlab(0, lo.x, hi.x, o.x, d.x, tIn, tOut, faceIn, faceOut) &&
        csgBoxSlab(1, lo.y, hi.y, o.y, d.y, tIn, tOut, faceIn, faceOut) &&
        csgBoxSlab(2, lo.z, hi.z, o.z, d.z, tIn, tOut, faceIn, faceOut)) ||
    !(tIn < tOut))
  {
    return 0;
  }
  iv.entry = csgAt(tIn, csgBoxNormal(faceIn), faceIn);
  iv.exit = csgAt(tOut, csgBoxNormal(faceOut), faceOut);
  return 1;
}

// Capped cylinder and frustum: the slab between the caps intersected with the inside of
// the double cone r(s) = r0 + (r1 - r0) s (s: 0 at p0, 1 at p1).
int csgIntersectFrustum(vec3 p0, vec3 p1, float R0, float R1, vec3 o, vec3 d,
  out CsgInterval iv)
{
  iv = CsgInterval(csgAt(0.0, vec3(0.0), 0), csgAt(0.0, vec3(0.0), 0));
  vec3 axis = p1 - p0;
  float h2 = dot(axis, axis);
  vec3 w = o - p0;
  float sw = dot(w, axis) / h2, sd = dot(d, axis) / h2;

  float slabIn = -CSG_INF, slabOut = CSG_INF;
  int capIn = 0, capOut = 0;
  if (sd == 0.0)
  {
    if (!(sw > 0.0 && sw < 1.0))
    {
      return 0;
    }
  }
  else
  {
    float t0 = -sw / sd, t1 = (1.0 - sw) / sd;
    slabIn = sd > 0.0 ? t0 : t1;
    slabOut = sd > 0.0 ? t1 : t0;
    capIn = sd > 0.0 ? 1 : 2;
    capOut = sd > 0.0 ? 2 : 1;
  }

  // Side: |radial(t)|^2 - r(t)^2 = A t^2 + 2 B t + C < 0.
  float k = R1 - R0;
  vec3 wp = w - sw * axis, dp = d - sd * axis;
  float e = R0 + k * sw, g = k * sd;
  float A = dot(dp, dp) - g * g;
  float B = dot(wp, dp) - e * g;
  float C = dot(wp, wp) - e * e;
  float sideIn = -CSG_INF, sideOut = CSG_INF;
  float r0, r1;
  if (A == 0.0)
  {
    if (B != 0.0)
    {
      if (B > 0.0)
      {
        sideOut = -C / (2.0 * B);
      }
      else
      {
        sideIn = -C / (2.0 * B);
      }
    }
    else if (!(C < 0.0))
    {
      return 0; // parallel to the side, outside it
    }
  }
  else if (csgSolveQuadratic(A, B, C, r0, r1))
  {
    if (A > 0.0)
    {
      sideIn = r0;
      sideOut = r1;
    }
    else
    {
      // One piece per nappe: keep the one in the slab where the radius is non-negative.
      float lo0 = slabIn, hi0 = min(slabOut, r0);
      float lo1 = max(slabIn, r1), hi1 = slabOut;
      if (lo0 < hi0 && e + g * 0.5 * (lo0 + hi0) >= 0.0)
      {
        sideOut = r0;
      }
      else if (lo1 < hi1 && e + g * 0.5 * (lo1 + hi1) >= 0.0)
      {
        sideIn = r1;
      }
      else
      {
        return 0;
      }
    }
  }
  else if (A > 0.0)
  {
    return 0; // the quadratic is never negative
  }

  float tIn = max(slabIn, sideIn), tOut = min(slabOut, sideOut);
  if (!(tIn < tOut))
  {
    return 0;
  }
  vec3 unitAxis = normalize(axis);
  float slope = k / sqrt(h2);
  vec3 nIn = sideIn > slabIn ? normalize(normalize(wp + tIn * dp) - slope * unitAxis)
                             : (capIn == 1 ? -unitAxis : unitAxis);
  vec3 nOut = sideOut < slabOut ? normalize(normalize(wp + tOut * dp) - slope * unitAxis)
                                : (capOut == 1 ? -unitAxis : unitAxis);
  iv.entry = csgAt(tIn, nIn, sideIn > slabIn ? 0 : capIn);
  iv.exit = csgAt(tOut, nOut, sideOut < slabOut ? 0 : capOut);
  return 1;
}

// The torus's quartic needs loops, which llvmpipe runs (masked) on every traversal step
// even where no torus is hit (csgEnterBox): its code is compiled in only for the scenes
// that have one, where the mapper defines CSG_HAS_TORUS.
#ifdef CSG_HAS_TORUS
// Polynomial c[base] + c[base + 1] x + ... + c[base + n] x^n (Horner).
float csgEvaluate(float c[20], int base, int n, float x)
{
  float v = c[base + n];
  for (int i = n - 1; i >= 0; --i)
  {
    v = v * x + c[base + i];
  }
  return v;
}

// Root in [a, b] where the polynomial at base changes sign: Newton inside a bisection
// bracket; the derivative's coefficients start at base + 5.
float csgBracketedRoot(float c[20], int base, int n, float a, float b)
{
  float fa = csgEvaluate(c, base, n, a);
  float x = 0.5 * (a + b);
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    float fx = csgEvaluate(c, base, n, x);
    if (fx == 0.0)
    {
      return x;
    }
    if ((fx > 0.0) == (fa > 0.0))
    {
      a = x;
    }
    else
    {
      b = x;
    }
    float slope = csgEvaluate(c, base + 5, n - 1, x);
    float next = slope != 0.0 ? x - fx / slope : 0.5 * (a + b);
    if (!(next > a && next < b))
    {
      next = 0.5 * (a + b);
    }
    if (next == x || b - a <= 4.0 * 1.1920929e-7 * abs(x))
    {
      return next;
    }
    x = next;
  }
  return x;
}

// Sign-changing roots of a quartic in [lo, hi], increasing (Yuksel, HPG 2022): the roots
// of each derivative split the interval into monotone pieces of the next.
int csgQuarticRoots(float c4[5], float lo, float hi, out float roots[4])
{
  // derivative k at offset 5 k (degree 4 - k).
  float derivative[20];
  for (int i = 0; i < 20; ++i)
  {
    derivative[i] = 0.0;
  }
  for (int i = 0; i <= 4; ++i)
  {
    derivative[i] = c4[i];
  }
  for (int k = 1; k < 4; ++k)
  {
    for (int i = 0; i <= 4 - k; ++i)
    {
      derivative[5 * k + i] = float(i + 1) * derivative[5 * (k - 1) + i + 1];
    }
  }
  float split[5];
  int count = 0;
  float linearRoot = -derivative[15] / derivative[16];
  if (linearRoot > lo && linearRoot < hi)
  {
    split[count++] = linearRoot;
  }
  for (int k = 2; k >= 0; --k)
  {
    int n = 4 - k;
    float found[4];
    int nFound = 0;
    float a = lo;
    float fa = csgEvaluate(derivative, 5 * k, n, a);
    for (int piece = 0; piece <= count; ++piece)
    {
      float b = piece < count ? split[piece] : hi;
      float fb = csgEvaluate(derivative, 5 * k, n, b);
      if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
      {
        found[nFound++] = csgBracketedRoot(derivative, 5 * k, n, a, b);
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

vec3 csgTorusNormal(vec3 center, vec3 axis, float major, vec3 o, vec3 d, float t)
{
  vec3 q = o + t * d - center;
  vec3 radial = q - dot(q, axis) * axis;
  return normalize(q - major * normalize(radial));
}

int csgIntersectTorus(vec3 center, vec3 axisIn, float major, float minor, vec3 o, vec3 d,
  out CsgInterval iv[2])
{
  // Centred, unit-direction coordinates scaled by 1.01 times the bounding sphere, u from
  // the ray point closest to the centre.
  iv[0] = CsgInterval(csgAt(0.0, vec3(0.0), 0), csgAt(0.0, vec3(0.0), 0));
  iv[1] = iv[0];
  vec3 axis = normalize(axisIn);
  float scale = 1.01 * (major + minor);
  float dLength = length(d);
  vec3 dn = (1.0 / dLength) * d;
  vec3 f = (1.0 / scale) * (o - center);
  float uClosest = -dot(f, dn);
  vec3 pc = f + uClosest * dn;
  float pc2 = dot(pc, pc);
  if (!(pc2 < 1.0))
  {
    return 0;
  }
  float halfChord = sqrt(1.0 - pc2);
  float R = major / scale, r = minor / scale;

  float b = dot(pc, dn);
  float g0 = pc2 + R * R - r * r;
  float pa = dot(pc, axis), da = dot(dn, axis);
  float alpha = 1.0 - da * da, beta = b - pa * da, gamma = pc2 - pa * pa;
  float c[5] = float[5](g0 * g0 - 4.0 * R * R * gamma, 4.0 * b * g0 - 8.0 * R * R * beta,
    4.0 * b * b + 2.0 * g0 - 4.0 * R * R * alpha, 4.0 * b, 1.0);
  float roots[4];
  int n = csgQuarticRoots(c, -halfChord, halfChord, roots);

  // Outside at both chord ends: the roots alternate entry, exit.
  int intervals = 0;
  for (int i = 0; i + 1 < n; i += 2)
  {
    float t0 = (uClosest + roots[i]) * scale / dLength;
    float t1 = (uClosest + roots[i + 1]) * scale / dLength;
    iv[intervals].entry = csgAt(t0, csgTorusNormal(center, axis, major, o, d, t0), 0);
    iv[intervals].exit = csgAt(t1, csgTorusNormal(center, axis, major, o, d, t1), 0);
    ++intervals;
  }
  return intervals;
}

#endif

int csgIntersectHalfspace(vec3 point, vec3 normal, vec3 o, vec3 d, out CsgInterval iv)
{
  float f = dot(o - point, normal), fd = dot(d, normal);
  vec3 n = normalize(normal);
  iv = CsgInterval(csgAt(-CSG_INF, vec3(0.0), 0), csgAt(CSG_INF, vec3(0.0), 0));
  if (fd == 0.0)
  {
    return f < 0.0 ? 1 : 0;
  }
  float t = -f / fd;
  if (fd < 0.0)
  {
    iv.entry = csgAt(t, n, 0);
  }
  else
  {
    iv.exit = csgAt(t, n, 0);
  }
  return 1;
}

// An interval of the object-space ray back on the world ray (shifted by shift, see below).
void csgToWorld(inout CsgInterval iv, float shift, mat3 normalMatrix)
{
  iv.entry.t += shift;
  iv.exit.t += shift;
  iv.entry.normal = csgNormalized(normalMatrix * iv.entry.normal);
  iv.exit.normal = csgNormalized(normalMatrix * iv.exit.normal);
}

// The intervals of the whole line inside primitive `id`, in increasing t. Object space
// through the inverse transform (t unchanged); normals back through its transpose.
int csgIntersectPrimitive(int id, vec3 origin, vec3 direction, out CsgInterval iv[2])
{
  int base = CSG_PRIMITIVE_TEXELS * id;
  vec4 header = texelFetch(csgPrimitives, base);
  vec3 A = texelFetch(csgPrimitives, base + 1).xyz;
  vec3 B = texelFetch(csgPrimitives, base + 2).xyz;
  vec4 row0 = texelFetch(csgPrimitives, base + 3);
  vec4 row1 = texelFetch(csgPrimitives, base + 4);
  vec4 row2 = texelFetch(csgPrimitives, base + 5);
  vec3 o = vec3(dot(row0.xyz, origin) + row0.w, dot(row1.xyz, origin) + row1.w,
    dot(row2.xyz, origin) + row2.w);
  vec3 d = vec3(dot(row0.xyz, direction), dot(row1.xyz, direction), dot(row2.xyz, direction));
  // Single precision only: restart the ray at its point closest to A so that the
  // quadratics see small numbers (from the near plane they cancel to ~1e-4); t is shifted
  // back below. The double reference needs no such step.
  float shift = dot(A - o, d) / dot(d, d);
  o += shift * d;
  int type = int(header.x);
  iv[1] = CsgInterval(csgAt(0.0, vec3(0.0), 0), csgAt(0.0, vec3(0.0), 0));
  int n = 0;
  if (type == CSG_SPHERE)
  {
    n = csgIntersectSphere(A, header.y, o, d, iv[0]);
  }
  else if (type == CSG_BOX)
  {
    n = csgIntersectBox(A, B, o, d, iv[0]);
  }
  else if (type == CSG_CYLINDER || type == CSG_CONE)
  {
    n = csgIntersectFrustum(A, B, header.y, header.z, o, d, iv[0]);
  }
#ifdef CSG_HAS_TORUS
  else if (type == CSG_TORUS)
  {
    n = csgIntersectTorus(A, B, header.y, header.z, o, d, iv);
  }
#endif
  else if (type == CSG_HALFSPACE)
  {
    n = csgIntersectHalfspace(A, B, o, d, iv[0]);
  }
  // The transpose of the object-from-world matrix (mat3 takes its rows as columns). Both
  // intervals, without a loop (csgEnterBox): an unused one stays unused.
  mat3 normalMatrix = mat3(row0.xyz, row1.xyz, row2.xyz);
  csgToWorld(iv[0], shift, normalMatrix);
  csgToWorld(iv[1], shift, normalMatrix);
  return n;
}
