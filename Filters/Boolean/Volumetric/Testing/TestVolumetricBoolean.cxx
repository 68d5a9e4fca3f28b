// SPDX-License-Identifier: BSD-3-Clause
// The volumetric boolean against the exact kernel on the same tessellated solids: union,
// intersection, difference, xor and at-least-2 of spheres and a box within 2 % in volume and
// closed; inputs only it takes (two overlapping shells in one input, a sphere with a hole, and
// when the shared data is there a real scan, the Stanford bunny, with a hole punched in it)
// against the exact kernel on their closed, separate equivalents; the stated voxel size; abort.
#include "csgMesh.h"
#include "csgPrimitiveTessellation.h"
#include "csgResultCheck.h"
#include "csgTestCheck.h"
#include "csgVolumetricBoolean.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace
{
using namespace csg;

Mesh Tessellated(const Primitive& primitive)
{
  TessellationOptions options;
  options.Resolution = 64;
  std::vector<int32_t> faceIds;
  return TessellatePrimitive(primitive, options, Box(), faceIds);
}

double Volume(const NaryBooleanResult& r)
{
  double volume = 0;
  for (int64_t f = 0; f < r.GetNumberOfPolygons(); ++f)
  {
    const int64_t* ids = r.PolygonVertices.data() + r.PolygonOffsets[f];
    const int64_t count = r.PolygonOffsets[f + 1] - r.PolygonOffsets[f];
    const double* a = &r.Points[3 * ids[0]];
    for (int64_t k = 1; k + 1 < count; ++k)
    {
      const double *b = &r.Points[3 * ids[k]], *c = &r.Points[3 * ids[k + 1]];
      volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                  a[2] * (b[0] * c[1] - b[1] * c[0])) /
        6;
    }
  }
  return volume;
}

std::unique_ptr<BooleanFunction> Function(const std::string& expression, int inputs)
{
  ParseError error;
  std::unique_ptr<BooleanFunction> f = BooleanFunction::Parse(expression, inputs, &error);
  CSG_CHECK(f != nullptr, "%s parses", expression.c_str());
  return f;
}

/** The volumetric result of `volumetric` against the exact one of `exact` (same solid). */
void Compare(const char* name, const std::string& expression, const std::vector<Mesh>& volumetric,
  const std::string& exactExpression, const std::vector<Mesh>& exact, double voxel = 0)
{
  const NaryBooleanResult reference = ComputeNaryBoolean(
    exact, *Function(exactExpression, static_cast<int>(exact.size())), NaryBooleanOptions());
  VolumetricOptions options;
  options.VoxelSize = voxel;
  const NaryBooleanResult r = ComputeVolumetricBoolean(
    volumetric, *Function(expression, static_cast<int>(volumetric.size())), options);
  CSG_CHECK(reference.Ok && r.Ok, "%s: %s / %s", name, reference.ErrorMessage.c_str(),
    r.ErrorMessage.c_str());
  const double want = Volume(reference), got = Volume(r);
  CSG_CHECK(std::fabs(got - want) <= 0.02 * want && want > 0,
    "%s: volumetric volume %.6f, exact %.6f (%.2f %%)", name, got, want, 100 * (got / want - 1));
  CSG_CHECK(CheckClosedOriented(
              static_cast<int64_t>(r.Points.size() / 3), r.PolygonOffsets, r.PolygonVertices)
              .empty(),
    "%s: closed and oriented", name);
  CSG_CHECK(r.Statistics.VoxelSize > 0 && r.Statistics.ErrorEstimate > 0, "%s: voxel stated", name);
  std::printf("%s: volumetric %.6f, exact %.6f (%+.2f %%), voxel %.4g, %zu triangles, %.3f s\n",
    name, got, want, 100 * (got / want - 1), r.Statistics.VoxelSize,
    static_cast<size_t>(r.GetNumberOfPolygons()), r.Statistics.TotalSeconds);
}

/** The polygons of a mesh file as CGAL reads them. */
Mesh ReadMesh(const std::string& path)
{
  std::vector<CGAL::Epick::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  CSG_CHECK(CGAL::IO::read_polygon_soup(path, points, polygons) && !polygons.empty(),
    "CGAL reads %s", path.c_str());
  Mesh mesh;
  for (const auto& p : points)
  {
    mesh.Points.insert(mesh.Points.end(), { p.x(), p.y(), p.z() });
  }
  for (const auto& polygon : polygons)
  {
    std::vector<int64_t> ids(polygon.begin(), polygon.end());
    mesh.AddFacet(ids.begin(), ids.end());
  }
  return mesh;
}

/** A real scan (closed) with one facet taken out, about a voxel across, in union with a box
 * over a corner of it: against the exact union of the whole scan and the box. */
void CheckHoledScan(const std::string& path)
{
  const Mesh scan = ReadMesh(path);
  Box bounds;
  for (int64_t v = 0; v < scan.GetNumberOfPoints(); ++v)
  {
    bounds.Add(Vec3(scan.Points[3 * v], scan.Points[3 * v + 1], scan.Points[3 * v + 2]));
  }
  const Vec3 centre = 0.5 * (bounds.lo + bounds.hi), extent = bounds.hi - bounds.lo;
  const double voxel = std::sqrt(Dot(extent, extent)) / 120;
  // The hole: the facet whose longest edge is nearest below the voxel, so that the narrow
  // band seals it.
  int64_t hole = -1;
  double holeSize = 0;
  for (int64_t f = 0; f < scan.GetNumberOfFacets(); ++f)
  {
    double longest = 0;
    const int64_t first = scan.FacetOffsets[f], count = scan.FacetOffsets[f + 1] - first;
    for (int64_t k = 0; k < count; ++k)
    {
      const double* a = &scan.Points[3 * scan.FacetVertices[first + k]];
      const double* b = &scan.Points[3 * scan.FacetVertices[first + (k + 1) % count]];
      longest = std::max(longest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
    if (longest <= voxel && longest > holeSize)
    {
      hole = f;
      holeSize = longest;
    }
  }
  CSG_CHECK(hole >= 0, "%s has a facet smaller than the voxel %.4g", path.c_str(), voxel);
  Mesh holed;
  holed.Points = scan.Points;
  for (int64_t f = 0; f < scan.GetNumberOfFacets(); ++f)
  {
    if (f != hole)
    {
      holed.AddFacet(scan.FacetVertices.begin() + scan.FacetOffsets[f],
        scan.FacetVertices.begin() + scan.FacetOffsets[f + 1]);
    }
  }
  const Mesh box = Tessellated(MakeBox(centre, bounds.hi + 0.25 * extent));
  std::printf("%s: hole %.4g across, voxel %.4g\n", path.c_str(), holeSize, voxel);
  Compare("holed scan | box", "0 | 1", { holed, box }, "0 | 1", { scan, box }, voxel);
}

Mesh Joined(const Mesh& a, const Mesh& b)
{
  Mesh m = a;
  const int64_t offset = a.GetNumberOfPoints();
  m.Points.insert(m.Points.end(), b.Points.begin(), b.Points.end());
  for (int64_t f = 0; f < b.GetNumberOfFacets(); ++f)
  {
    std::vector<int64_t> ids;
    for (int64_t k = b.FacetOffsets[f]; k < b.FacetOffsets[f + 1]; ++k)
    {
      ids.push_back(b.FacetVertices[k] + offset);
    }
    m.AddFacet(ids.begin(), ids.end());
  }
  return m;
}
}

int main()
{
  const Mesh a = Tessellated(MakeSphere(Vec3(0, 0, 0), 1));
  const Mesh b = Tessellated(MakeSphere(Vec3(0.9, 0.2, 0.1), 0.8));
  const Mesh c = Tessellated(MakeSphere(Vec3(0.3, 0.9, -0.2), 0.7));
  const Mesh box = Tessellated(MakeBox(Vec3(-0.5, -1.5, -0.4), Vec3(1.5, 0.3, 0.6)));
  for (const char* e : { "0 | 1", "0 & 1", "0 - 1", "0 ^ 1" })
  {
    Compare(e, e, { a, box }, e, { a, box });
  }
  Compare("atleast(2, 0..2)", "atleast(2, 0..2)", { a, b, c }, "atleast(2, 0..2)", { a, b, c });

  // Two overlapping shells in one input: their union.
  Compare(
    "(a and b in one input) | box", "0 | 1", { Joined(a, b), box }, "0 | 1 | 2", { a, b, box });
  // A sphere with a hole of one facet (about 0.1 across), closed by voxels of 0.05.
  Mesh open;
  open.Points = a.Points;
  for (int64_t f = 0; f < a.GetNumberOfFacets(); ++f)
  {
    if (f != 300)
    {
      open.AddFacet(a.FacetVertices.begin() + a.FacetOffsets[f],
        a.FacetVertices.begin() + a.FacetOffsets[f + 1]);
    }
  }
  Compare("holed sphere - box", "0 - 1", { open, box }, "0 - 1", { a, box }, 0.05);

  // The same hole at the automatic voxel (0.016) lets the outside in: an error, not nothing.
  const NaryBooleanResult flooded =
    ComputeVolumetricBoolean({ open, box }, *Function("0 - 1", 2), VolumetricOptions());
  CSG_CHECK(!flooded.Ok && flooded.ErrorMessage.find("input 0") != std::string::npos &&
      flooded.Points.empty(),
    "a hole wider than the voxels is refused (%s)", flooded.ErrorMessage.c_str());

  const char* env = std::getenv("VTKCSG_DATA");
  const std::string source = __FILE__;
  const std::string data =
    env ? std::string(env) : source.substr(0, source.rfind('/')) + "/../../../../../shared/data";
  const std::string bunny = data + "/meshes/libigl-tutorial-data/bunny.off";
  if (std::FILE* file = std::fopen(bunny.c_str(), "r"))
  {
    std::fclose(file);
    CheckHoledScan(bunny);
  }
  else
  {
    std::printf("%s absent: the scan case is skipped\n", bunny.c_str());
  }

  // The voxel asked for is the voxel used; abort.
  VolumetricOptions fine;
  fine.VoxelSize = 0.01;
  const NaryBooleanResult r = ComputeVolumetricBoolean({ a }, *Function("0", 1), fine);
  CSG_CHECK(r.Ok && r.Statistics.VoxelSize == 0.01, "voxel size 0.01 used");
  VolumetricOptions abort;
  abort.Progress = [](double) { return false; };
  const NaryBooleanResult aborted =
    ComputeVolumetricBoolean({ a, box }, *Function("0 | 1", 2), abort);
  CSG_CHECK(!aborted.Ok && aborted.ErrorMessage == "aborted" && aborted.Points.empty(), "abort");
  return csgtest::Finish("TestVolumetricBoolean");
}
