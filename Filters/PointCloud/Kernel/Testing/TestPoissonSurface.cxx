// SPDX-License-Identifier: BSD-3-Clause
// Scan to solid against what the points were sampled from: 20,000 points of a unit sphere
// (with their normals, and without: estimated) and of a closed scanned model from the shared
// data (the Stanford armadillo, read and measured by CGAL); the surface must be closed and
// consistently oriented (checked here, edge by edge), within 3 % of the volume, its vertices within
// 1 % of the diagonal of the original surface on average, and taken by the exact boolean: a block
// minus it (a mould) has the block's volume less the surface's.
#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPoissonSurface.h"
#include "csgTestCheck.h"
#include "csgTestRandom.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <utility>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
constexpr int64_t SampleCount = 20000;
const double Pi = std::acos(-1.0);

/** Every edge used once in each direction: closed and consistently oriented. */
bool ClosedAndOriented(const csg::Mesh& mesh)
{
  std::map<std::pair<int64_t, int64_t>, int> edges;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t b = mesh.FacetOffsets[f], e = mesh.FacetOffsets[f + 1];
    for (int64_t k = b; k < e; ++k)
    {
      ++edges[{ mesh.FacetVertices[k], mesh.FacetVertices[k + 1 < e ? k + 1 : b] }];
    }
  }
  for (const auto& [edge, count] : edges)
  {
    const auto twin = edges.find({ edge.second, edge.first });
    if (count != 1 || twin == edges.end() || twin->second != 1)
    {
      return false;
    }
  }
  return !edges.empty();
}

/** The volume of a box minus the surface, by the exact boolean. */
double MouldVolume(const csg::Mesh& surface, const double lo[3], const double hi[3])
{
  csg::Mesh block;
  for (int k = 0; k < 8; ++k)
  {
    block.AddPoint(k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]);
  }
  block.AddFacet({ 0, 2, 3, 1 });
  block.AddFacet({ 4, 5, 7, 6 });
  block.AddFacet({ 0, 1, 5, 4 });
  block.AddFacet({ 2, 6, 7, 3 });
  block.AddFacet({ 0, 4, 6, 2 });
  block.AddFacet({ 1, 3, 7, 5 });
  auto f = csg::BooleanFunction::Parse("0 - 1", 2, nullptr);
  const csg::NaryBooleanResult mould = csg::ComputeNaryBoolean({ block, surface }, *f, {});
  CSG_CHECK(mould.Ok, "the exact boolean takes the surface: %s", mould.ErrorMessage.c_str());
  csg::Mesh result;
  result.Points = mould.Points;
  result.FacetOffsets = mould.PolygonOffsets;
  result.FacetVertices = mould.PolygonVertices;
  return mould.Ok ? csg::MeshVolume(result) : 0;
}

/** Reconstructs `cloud` and checks it against the volume and distance of its original. */
void CheckSurface(const char* name, const csg::OrientedCloud& cloud, double volume, double diagonal,
  const std::function<double(const double*)>& distance)
{
  const csg::PoissonSurfaceResult result = csg::ReconstructPoissonSurface(cloud, {});
  CSG_CHECK(result.Ok, "%s: %s", name, result.ErrorMessage.c_str());
  if (!result.Ok)
  {
    return;
  }
  const csg::Mesh& surface = result.Surface;
  CSG_CHECK(result.Statistics.NormalsEstimated == cloud.Normals.empty(), "%s", name);
  CSG_CHECK(ClosedAndOriented(surface), "%s: closed and consistently oriented", name);
  const double error = csg::MeshVolume(surface) / volume - 1;
  CSG_CHECK(
    std::abs(error) < 0.03, "%s: volume %.4g against %.4g", name, csg::MeshVolume(surface), volume);
  double sum = 0;
  for (int64_t i = 0; i < surface.GetNumberOfPoints(); ++i)
  {
    sum += distance(&surface.Points[3 * i]);
  }
  const double mean = sum / static_cast<double>(surface.GetNumberOfPoints());
  CSG_CHECK(mean < 0.01 * diagonal, "%s: mean distance %.3g, diagonal %.3g", name, mean, diagonal);
  std::printf("%s: %lld triangles (%lld holes filled), volume %+.2f %%, mean distance %.2g of "
              "the diagonal, normals %.2f s, Poisson %.2f s, cleaning %.2f s\n",
    name, static_cast<long long>(surface.GetNumberOfFacets()),
    static_cast<long long>(result.Statistics.FilledHoles), 100 * error, mean / diagonal,
    result.Statistics.NormalsSeconds, result.Statistics.ReconstructionSeconds,
    result.Statistics.CleaningSeconds);

  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (int64_t i = 0; i < surface.GetNumberOfPoints(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], surface.Points[3 * i + a] - 0.1 * diagonal);
      hi[a] = std::max(hi[a], surface.Points[3 * i + a] + 0.1 * diagonal);
    }
  }
  const double block = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  const double mould = MouldVolume(surface, lo, hi);
  CSG_CHECK(std::abs(mould - (block - csg::MeshVolume(surface))) < 1e-9 * block,
    "%s: the mould's volume %.12g, the block less the surface %.12g", name, mould,
    block - csg::MeshVolume(surface));
}

void CheckSphere(bool withNormals)
{
  csg::OrientedCloud cloud;
  std::mt19937_64 rng(1);
  for (int64_t i = 0; i < SampleCount; ++i)
  {
    const double z = 2 * csgtest::Uniform(rng) - 1, phi = 2 * Pi * csgtest::Uniform(rng);
    const double r = std::sqrt(1 - z * z);
    const double p[3] = { r * std::cos(phi), r * std::sin(phi), z };
    cloud.Points.insert(cloud.Points.end(), p, p + 3);
    if (withNormals)
    {
      cloud.Normals.insert(cloud.Normals.end(), p, p + 3);
    }
  }
  CheckSurface(withNormals ? "sphere" : "sphere, normals estimated", cloud, 4 * Pi / 3,
    2 * std::sqrt(3.0), [](const double* p) {
      return std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1);
    });
}

void CheckScan(const std::string& path)
{
  SurfaceMesh scan;
  CSG_CHECK(CGAL::IO::read_polygon_mesh(path, scan), "CGAL reads %s", path.c_str());
  CGAL::Polygon_mesh_processing::triangulate_faces(scan);
  // Points by area, each with its triangle's normal.
  std::vector<SurfaceMesh::Face_index> faces(scan.faces().begin(), scan.faces().end());
  std::vector<double> cumulative;
  double area = 0;
  for (auto f : faces)
  {
    area += CGAL::Polygon_mesh_processing::face_area(f, scan);
    cumulative.push_back(area);
  }
  csg::OrientedCloud cloud;
  std::mt19937_64 rng(7);
  for (int64_t i = 0; i < SampleCount; ++i)
  {
    const size_t f = static_cast<size_t>(
      std::lower_bound(cumulative.begin(), cumulative.end(), area * csgtest::Uniform(rng)) -
      cumulative.begin());
    std::vector<Kernel::Point_3> corners;
    for (auto v :
      CGAL::vertices_around_face(scan.halfedge(faces[std::min(f, faces.size() - 1)]), scan))
    {
      corners.push_back(scan.point(v));
    }
    double u = csgtest::Uniform(rng), w = csgtest::Uniform(rng);
    if (u + w > 1)
    {
      u = 1 - u;
      w = 1 - w;
    }
    const Kernel::Point_3 p =
      corners[0] + u * (corners[1] - corners[0]) + w * (corners[2] - corners[0]);
    const Kernel::Vector_3 n =
      CGAL::cross_product(corners[1] - corners[0], corners[2] - corners[0]);
    cloud.Points.insert(cloud.Points.end(), { p.x(), p.y(), p.z() });
    cloud.Normals.insert(cloud.Normals.end(), { n.x(), n.y(), n.z() });
  }
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree(faces.begin(), faces.end(), scan);
  const auto box = CGAL::Polygon_mesh_processing::bbox(scan);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) +
    CGAL::square(box.ymax() - box.ymin()) + CGAL::square(box.zmax() - box.zmin()));
  CheckSurface(path.substr(path.rfind('/') + 1).c_str(), cloud,
    CGAL::Polygon_mesh_processing::volume(scan), diagonal, [&](const double* p) {
      return std::sqrt(tree.squared_distance(Kernel::Point_3(p[0], p[1], p[2])));
    });
}

void CheckRefusals()
{
  csg::OrientedCloud empty;
  CSG_CHECK(!csg::ReconstructPoissonSurface(empty, {}).Ok, "an empty cloud is refused");
  csg::OrientedCloud nan;
  nan.Points.assign(3 * 100, std::nan(""));
  const auto refused = csg::ReconstructPoissonSurface(nan, {});
  CSG_CHECK(!refused.Ok && refused.ErrorMessage.find("usable points") != std::string::npos,
    "a cloud of NaN is refused: %s", refused.ErrorMessage.c_str());
  csg::OrientedCloud mismatched;
  mismatched.Points.assign(3 * 100, 0.5);
  mismatched.Normals.assign(3 * 99, 1.0);
  CSG_CHECK(!csg::ReconstructPoissonSurface(mismatched, {}).Ok, "99 normals for 100 points");
}
}

int main()
{
  CheckRefusals();
  CheckSphere(true);
  CheckSphere(false);
  const char* env = std::getenv("VTKCSG_DATA");
  const std::string source = __FILE__;
  const std::string data =
    (env ? std::string(env) : source.substr(0, source.rfind('/')) + "/../../../../../shared/data");
  // The Stanford armadillo: a real scan, closed (genus 0), thin fingers and ears.
  const std::string scan = data + "/meshes/libigl-tutorial-data/armadillo.obj";
  if (std::FILE* file = std::fopen(scan.c_str(), "r"))
  {
    std::fclose(file);
    CheckScan(scan);
  }
  else
  {
    std::printf("%s absent: the scan case is skipped\n", scan.c_str());
  }
  return csgtest::Finish("TestPoissonSurface");
}
