// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADResize.h"

#include "csgOpenSCADMeshNodes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csg
{
namespace openscad
{
namespace
{
/** A number or a vector of up to three numbers (booleans as 0 and 1) as x, y, z; the
 * entries not given are 0, as are infinite and NaN ones. */
void Triple(const Arguments& args, const char* name, int position, double out[3])
{
  out[0] = out[1] = out[2] = 0;
  const Value* v = args.Get(name, position);
  if (!v)
  {
    return;
  }
  const auto number = [](const Value& x) {
    return x.Type == Value::Kind::Number || x.Type == Value::Kind::Bool;
  };
  if (number(*v))
  {
    out[0] = out[1] = out[2] = v->Number;
  }
  else if (v->Type == Value::Kind::Vector && v->Items.size() <= 3)
  {
    for (size_t i = 0; i < v->Items.size(); ++i)
    {
      if (!number(v->Items[i]))
      {
        args.Wrong(*v, name, "a number or a vector of numbers");
      }
      out[i] = v->Items[i].Number;
    }
  }
  else
  {
    args.Wrong(*v, name, "a number or a vector of numbers");
  }
  for (int i = 0; i < 3; ++i)
  {
    out[i] = std::isfinite(out[i]) ? out[i] : 0;
  }
}
}

void ResizeScale(const Arguments& args, const double size[3], int dimensions, double scale[3])
{
  double newsize[3], automatic[3];
  Triple(args, "newsize", 0, newsize);
  Triple(args, "auto", 1, automatic);
  for (double& n : newsize)
  {
    n = std::max(n, 0.0); // OpenSCAD ignores negative sizes: no mirror
  }
  scale[0] = scale[1] = scale[2] = 1;
  if (dimensions == 2)
  {
    // OpenSCAD's Polygon2d::resize.
    const int largest = newsize[1] != 0 && newsize[1] > newsize[0] ? 1 : 0;
    double own[2];
    for (int i = 0; i < 2; ++i)
    {
      own[i] = newsize[i] > 0 ? newsize[i] / size[i] : 1;
    }
    for (int i = 0; i < 2; ++i)
    {
      scale[i] = automatic[i] == 0 || newsize[i] > 0 ? own[i] : own[largest];
    }
    return;
  }
  // OpenSCAD's CGALUtils::computeResizeTransform.
  int largest = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (newsize[i] != 0)
    {
      if (size[i] == 0)
      {
        scale[0] = scale[1] = scale[2] = 1;
        return;
      }
      scale[i] = newsize[i] / size[i];
      largest = newsize[i] > newsize[largest] ? i : largest;
    }
  }
  const double ratio = newsize[largest] != 0 ? newsize[largest] / size[largest] : 1;
  for (int i = 0; i < 3; ++i)
  {
    if (automatic[i] != 0 && newsize[i] == 0)
    {
      scale[i] = ratio;
    }
  }
}

Planar Resize(const Planar& shape, const Arguments& args, const double placement[12])
{
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (const auto& outline : shape.Outlines)
  {
    for (const Point2& p : outline)
    {
      for (int i = 0; i < 2; ++i)
      {
        lo[i] = std::min(lo[i], p[i]);
        hi[i] = std::max(hi[i], p[i]);
      }
    }
  }
  const double size[3] = { hi[0] - lo[0], hi[1] - lo[1], 0 };
  double scale[3];
  ResizeScale(args, size, 2, scale);
  const double local[12] = { scale[0], 0, 0, 0, 0, scale[1], 0, 0, 0, 0, 1, 0 };
  double composed[12];
  Compose(placement, local, composed);
  return Transformed(shape, composed);
}

Resized Resize(Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  const Arguments& args, const double placement[12], std::string& error)
{
  std::vector<double> points;
  if (!SolidPoints(scene, facets, node, points, error))
  {
    return Resized::Failed;
  }
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i)
  {
    lo[i] = std::numeric_limits<double>::infinity();
    hi[i] = -lo[i];
  }
  for (size_t k = 0; k < points.size(); ++k)
  {
    lo[k % 3] = std::min(lo[k % 3], points[k]);
    hi[k % 3] = std::max(hi[k % 3], points[k]);
  }
  const double size[3] = { hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] };
  double scale[3];
  ResizeScale(args, size, 3, scale);
  const double local[12] = { scale[0], 0, 0, 0, 0, scale[1], 0, 0, 0, 0, scale[2], 0 };
  double m[12];
  Compose(placement, local, m);
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (!std::all_of(m, m + 12, [](double x) { return std::isfinite(x); }) || det == 0)
  {
    return Resized::Flat;
  }
  bool placed = true;
  VisitPostOrder(
    scene, node,
    [&](int32_t leaf) {
      Primitive& p = scene.Primitives[scene.Nodes[leaf].Primitive];
      double composed[12];
      Compose(m, p.Transform, composed);
      double matrix[16] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 };
      std::copy(composed, composed + 12, matrix);
      placed = placed && SetTransform(p, matrix);
      return true;
    },
    [](int32_t) { return true; });
  if (!placed)
  {
    error = "the scale is too small to invert";
    return Resized::Failed;
  }
  return Resized::Placed;
}
}
}
