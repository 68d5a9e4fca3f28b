// SPDX-License-Identifier: BSD-3-Clause
// Small vector types shared by the kernel stages. Only plain double arithmetic: the
// predicates that decide topology are spelled out where they are used.
#ifndef csgGeometry_h
#define csgGeometry_h

#include <algorithm>
#include <cmath>
#include <limits>

namespace csg
{
struct Vec3
{
  double x = 0, y = 0, z = 0;
  Vec3() = default;
  Vec3(double a, double b, double c)
    : x(a)
    , y(b)
    , z(c)
  {
  }
  explicit Vec3(const double* p)
    : x(p[0])
    , y(p[1])
    , z(p[2])
  {
  }
  double operator[](int i) const;
  double& operator[](int i);
};

// Indexing through member pointers: one load where a chain of compares would test the axis
// (the split and clipping loops index by axis).
inline constexpr double Vec3::*Vec3Coordinates[3] = { &Vec3::x, &Vec3::y, &Vec3::z };
inline double Vec3::operator[](int i) const
{
  return this->*Vec3Coordinates[i];
}
inline double& Vec3::operator[](int i)
{
  return this->*Vec3Coordinates[i];
}

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
inline Vec3 operator-(const Vec3& a)
{
  return { -a.x, -a.y, -a.z };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a.x, s * a.y, s * a.z };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return n > 0 ? (1.0 / n) * a : a;
}

/** Oriented plane n.x + d = 0, n of unit length pointing out of the solid. */
struct Plane
{
  Vec3 n;
  double d = 0;
  double Eval(const Vec3& p) const { return Dot(n, p) + d; }
};

struct Box
{
  Vec3 lo{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  Vec3 hi{ -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };

  void Add(const Vec3& p)
  {
    lo = Vec3(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
    hi = Vec3(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
  }
  void Add(const Box& b)
  {
    lo = Vec3(std::min(lo.x, b.lo.x), std::min(lo.y, b.lo.y), std::min(lo.z, b.lo.z));
    hi = Vec3(std::max(hi.x, b.hi.x), std::max(hi.y, b.hi.y), std::max(hi.z, b.hi.z));
  }
  bool Empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  bool Overlaps(const Box& b) const
  {
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z &&
      b.lo.z <= hi.z;
  }
  Box Intersection(const Box& b) const
  {
    Box r;
    r.lo = Vec3(std::max(lo.x, b.lo.x), std::max(lo.y, b.lo.y), std::max(lo.z, b.lo.z));
    r.hi = Vec3(std::min(hi.x, b.hi.x), std::min(hi.y, b.hi.y), std::min(hi.z, b.hi.z));
    return r;
  }
  bool Contains(const Box& b) const
  {
    return lo.x <= b.lo.x && b.hi.x <= hi.x && lo.y <= b.lo.y && b.hi.y <= hi.y && lo.z <= b.lo.z &&
      b.hi.z <= hi.z;
  }
  bool Contains(const Vec3& p) const
  {
    return lo.x <= p.x && p.x <= hi.x && lo.y <= p.y && p.y <= hi.y && lo.z <= p.z && p.z <= hi.z;
  }
  Vec3 Center() const { return 0.5 * (lo + hi); }
  double Diagonal() const { return Empty() ? 0.0 : Norm(hi - lo); }
};
}

#endif
