// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADSolids.h"

#include <cmath>
#include <limits>
#include <string>

namespace csg
{
namespace openscad
{
namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();
// More segments than this on a circle is no model anyone means, and a sphere of them already
// has 8 million points: refused rather than left to exhaust memory.
constexpr double MaxFn = 4096;

/** r or d/2 (d wins, as in OpenSCAD); NaN when neither is given. */
double Radius(const Arguments& args, const char* r, const char* d, int position)
{
  const double diameter = args.Number(d, -1, std::numeric_limits<double>::quiet_NaN());
  return std::isnan(diameter) ? args.Number(r, position, std::numeric_limits<double>::quiet_NaN())
                              : diameter / 2;
}
}

OpenSCADFacets FacetControls(const Arguments& args)
{
  OpenSCADFacets facets;
  facets.Fn = args.Number("$fn", -1, facets.Fn);
  if (std::isfinite(facets.Fn) && facets.Fn > MaxFn)
  {
    args.Wrong(*args.Get("$fn"), "$fn", ("at most " + std::to_string(int(MaxFn))).c_str());
  }
  facets.Fa = args.Number("$fa", -1, facets.Fa);
  facets.Fs = args.Number("$fs", -1, facets.Fs);
  return facets;
}

bool Solid(const std::string& module, const Arguments& args, const double transform[12],
  Primitive& primitive)
{
  const auto positive = [](double x) { return x > 0 && x < Inf; };
  const double* m = transform;
  if (module == "sphere")
  {
    const double r = Radius(args, "r", "d", 0);
    const double radius = std::isnan(r) ? 1 : r;
    if (!positive(radius))
    {
      return false;
    }
    primitive = MakeSphere(Vec3(), radius);
  }
  else if (module == "cube")
  {
    Vec3 size(1, 1, 1);
    if (const Value* s = args.Get("size", 0))
    {
      if (s->Type == Value::Kind::Number)
      {
        size = Vec3(s->Number, s->Number, s->Number);
      }
      else if (s->Type == Value::Kind::Vector && s->Items.size() == 3 &&
        s->Items[0].Type == Value::Kind::Number && s->Items[1].Type == Value::Kind::Number &&
        s->Items[2].Type == Value::Kind::Number)
      {
        size = Vec3(s->Items[0].Number, s->Items[1].Number, s->Items[2].Number);
      }
      else
      {
        args.Wrong(*s, "size", "a number or [x, y, z]");
      }
    }
    if (!(positive(size.x) && positive(size.y) && positive(size.z)))
    {
      return false;
    }
    const Vec3 lo = args.Flag("center", 1) ? -0.5 * size : Vec3();
    primitive = MakeBox(lo, lo + size);
  }
  else
  {
    const double h = args.Number("h", 0, 1);
    const double r = Radius(args, "r", "d", -1);
    const double r1 = Radius(args, "r1", "d1", 1), r2 = Radius(args, "r2", "d2", 2);
    const double bottom = !std::isnan(r1) ? r1 : !std::isnan(r) ? r : 1;
    const double top = !std::isnan(r2) ? r2 : !std::isnan(r) ? r : 1;
    if (!positive(h) || !(bottom >= 0 && top >= 0 && bottom < Inf && top < Inf) ||
      bottom + top == 0)
    {
      return false;
    }
    const double z0 = args.Flag("center", 3) ? -h / 2 : 0;
    const Vec3 p0(0, 0, z0), p1(0, 0, z0 + h);
    primitive = bottom == top ? MakeCylinder(p0, p1, bottom) : MakeCone(p0, p1, bottom, top);
  }

  if (m[0] == 1 && m[1] == 0 && m[2] == 0 && m[4] == 0 && m[5] == 1 && m[6] == 0 && m[8] == 0 &&
    m[9] == 0 && m[10] == 1)
  {
    // A pure translation is baked into the parameters: no per-ray transform cost.
    const Vec3 t(m[3], m[7], m[11]);
    primitive.A = primitive.A + t;
    if (module != "sphere")
    {
      primitive.B = primitive.B + t;
    }
  }
  else
  {
    const double full[16] = { m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10],
      m[11], 0, 0, 0, 1 };
    if (!SetTransform(primitive, full))
    {
      return false; // singular: flattened to no volume
    }
  }
  return true;
}
}
}
