// SPDX-License-Identifier: BSD-3-Clause
// Point clouds cropped by CSG solids against PCL in the same run, on a real depth frame
// (office1.pcd of the shared data, 307,200 points with NaNs): a box against pcl::CropBox, a
// tessellated cylinder (exact winding numbers) against pcl::CropHull, and a room minus a few
// hundred boxes and cylinders, which PCL cannot express, against Scene::Contains point by
// point. Each figure is the best of a few runs on all threads; then one cold `vtkcsg crop`
// process with I/O, and the peak memory.
//   csgCropBenchmark [CLOUD.pcd] [--vtkcsg PATH] [--primitives N]
#include "csgPointMembership.h"
#include "csgPrimitiveTessellation.h"
#include "csgSceneJSON.h"
#include "csgTestRandom.h"

#include <pcl/filters/crop_box.h>
#include <pcl/filters/crop_hull.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <string>

namespace
{
using Clock = std::chrono::steady_clock;
using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;
constexpr int Repeats = 5;

double Best(const std::function<void()>& work)
{
  double best = 1e300;
  for (int r = 0; r < Repeats; ++r)
  {
    const auto start = Clock::now();
    work();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
  }
  return best;
}

int64_t Ours(const csg::Scene& scene, const std::vector<csg::Vec3>& points, double& seconds)
{
  std::vector<csg::PointClass> classes;
  csg::MembershipCounts counts;
  seconds = Best([&] { csg::ClassifyPoints(scene, points, {}, classes, counts); });
  return counts.Inside;
}

void Report(const char* name, size_t points, int64_t ours, double ourSeconds, int64_t peer,
  double peerSeconds, const char* peerName)
{
  std::printf("%-10s %zu points: ours %lld inside in %.4f s (%.1f M points/s); %s %lld in %.4f s"
              " (ours %.2fx faster)\n",
    name, points, static_cast<long long>(ours), ourSeconds, points / ourSeconds * 1e-6, peerName,
    static_cast<long long>(peer), peerSeconds, peerSeconds / ourSeconds);
}

/** A room (the cloud's box) minus `count` random boxes and upright cylinders within it. */
csg::Scene Room(const csg::Box& box, int count)
{
  std::mt19937_64 rng(5);
  csg::Scene scene;
  const int32_t room = scene.AddLeaf(scene.AddPrimitive(csg::MakeBox(box.lo, box.hi)));
  const csg::Vec3 extent = box.hi - box.lo;
  int32_t furniture = -1;
  for (int k = 0; k < count; ++k)
  {
    csg::Vec3 at;
    for (int axis = 0; axis < 3; ++axis)
    {
      at[axis] = csgtest::Uniform(rng, box.lo[axis], box.hi[axis]);
    }
    const double size = 0.02 * Norm(extent) * (0.5 + csgtest::Uniform(rng));
    const csg::Primitive p = k % 2 == 0
      ? csg::MakeBox(at, at + csg::Vec3(size, size * 0.7, size * 1.3))
      : csg::MakeCylinder(at, at + csg::Vec3(0, size * 2, 0), size * 0.4);
    const int32_t leaf = scene.AddLeaf(scene.AddPrimitive(p));
    furniture = furniture < 0 ? leaf : scene.AddOperation(csg::NodeType::Union, furniture, leaf);
  }
  scene.Root = scene.AddOperation(csg::NodeType::Difference, room, furniture);
  scene.Finalize();
  return scene;
}
}

int main(int argc, char* argv[])
{
  std::string path = std::string(VTKCSG_SOURCE_DIR) + "/../shared/data/pointclouds/pcl/office1.pcd";
  std::string vtkcsg = std::string(VTKCSG_BINARY_DIR) + "/bin/vtkcsg";
  int primitives = 300;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--vtkcsg" && i + 1 < argc)
    {
      vtkcsg = argv[++i];
    }
    else if (a == "--primitives" && i + 1 < argc)
    {
      primitives = std::atoi(argv[++i]);
    }
    else
    {
      path = a;
    }
  }
  Cloud::Ptr cloud(new Cloud);
  if (!std::ifstream(path) || pcl::io::loadPCDFile(path, *cloud) < 0)
  {
    std::printf(
      "csgCropBenchmark: no cloud at %s (the shared data): nothing measured\n", path.c_str());
    return 0;
  }
  std::vector<csg::Vec3> points;
  csg::Box box;
  for (const pcl::PointXYZRGB& p : *cloud)
  {
    points.emplace_back(p.x, p.y, p.z);
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
    {
      box.Add(points.back());
    }
  }
  std::printf("%s: %zu points, box (%g %g %g) - (%g %g %g)\n", path.c_str(), points.size(),
    box.lo.x, box.lo.y, box.lo.z, box.hi.x, box.hi.y, box.hi.z);
  const csg::Vec3 c = box.Center(), e = 0.25 * (box.hi - box.lo);

  // A box: pcl::CropBox.
  csg::Scene single;
  single.Root = single.AddLeaf(single.AddPrimitive(csg::MakeBox(c - e, c + e)));
  single.Finalize();
  double ourSeconds = 0;
  const int64_t ours = Ours(single, points, ourSeconds);
  pcl::CropBox<pcl::PointXYZRGB> cropBox;
  cropBox.setMin(Eigen::Vector4f(c.x - e.x, c.y - e.y, c.z - e.z, 1));
  cropBox.setMax(Eigen::Vector4f(c.x + e.x, c.y + e.y, c.z + e.z, 1));
  cropBox.setInputCloud(cloud);
  pcl::Indices kept;
  const double boxSeconds = Best([&] { cropBox.filter(kept); });
  Report("box", points.size(), ours, ourSeconds, static_cast<int64_t>(kept.size()), boxSeconds,
    "pcl::CropBox");

  // A tessellated cylinder: its exact winding number against pcl::CropHull's ray parity.
  csg::TessellationOptions tessellation;
  tessellation.Resolution = 64;
  std::vector<int32_t> faceIds;
  const csg::Mesh cylinder = csg::TessellatePrimitive(
    csg::MakeCylinder(c - csg::Vec3(0, e.y, 0), c + csg::Vec3(0, e.y, 0), std::min(e.x, e.z)),
    tessellation, csg::Box(), faceIds);
  std::vector<csg::PointClass> classes;
  csg::MembershipCounts counts;
  const double hullSeconds =
    Best([&] { csg::ClassifyPoints(cylinder, points, {}, classes, counts); });
  Cloud::Ptr hull(new Cloud);
  for (size_t k = 0; k < cylinder.Points.size(); k += 3)
  {
    pcl::PointXYZRGB p;
    p.x = static_cast<float>(cylinder.Points[k]);
    p.y = static_cast<float>(cylinder.Points[k + 1]);
    p.z = static_cast<float>(cylinder.Points[k + 2]);
    hull->push_back(p);
  }
  std::vector<pcl::Vertices> polygons;
  for (int64_t f = 0; f < cylinder.GetNumberOfFacets(); ++f)
  {
    for (int64_t k = cylinder.FacetOffsets[f] + 1; k + 1 < cylinder.FacetOffsets[f + 1]; ++k)
    {
      pcl::Vertices triangle;
      for (int64_t id : { cylinder.FacetVertices[cylinder.FacetOffsets[f]],
             cylinder.FacetVertices[k], cylinder.FacetVertices[k + 1] })
      {
        triangle.vertices.push_back(static_cast<uint32_t>(id));
      }
      polygons.push_back(triangle);
    }
  }
  pcl::CropHull<pcl::PointXYZRGB> cropHull;
  cropHull.setHullCloud(hull);
  cropHull.setHullIndices(polygons);
  cropHull.setDim(3);
  cropHull.setInputCloud(cloud);
  pcl::Indices inHull;
  const double cropHullSeconds = Best([&] { cropHull.filter(inHull); });
  Report("cylinder", points.size(), counts.Inside, hullSeconds, static_cast<int64_t>(inHull.size()),
    cropHullSeconds, "pcl::CropHull");

  // A room minus its furniture: against Scene::Contains point by point, on one thread.
  const csg::Scene room = Room(box, primitives);
  const int64_t roomInside = Ours(room, points, ourSeconds);
  int64_t reference = 0;
  const double referenceSeconds = Best([&] {
    reference = 0;
    for (const csg::Vec3& p : points)
    {
      reference += std::isfinite(p.x) && room.Contains(room.Root, p);
    }
  });
  char name[32];
  std::snprintf(name, sizeof name, "room-%d", primitives);
  Report(name, points.size(), roomInside, ourSeconds, reference, referenceSeconds,
    "Scene::Contains (1 thread)");
  const bool agree = roomInside == reference && ours == static_cast<int64_t>(kept.size());

  // What a user sees: one cold process, reading and writing the cloud.
  std::string error;
  const std::string scenePath = "csgCropBenchmark-room.csg.json";
  csg::WriteSceneJSONFile(scenePath, room, &error);
  const std::string command =
    "'" + vtkcsg + "' crop " + scenePath + " --points '" + path + "' -o csgCropBenchmark-kept.pcd";
  const auto start = Clock::now();
  FILE* output = popen(command.c_str(), "r");
  // The process's own figure: reading the solid and the cloud, cropping, writing.
  double inProcess = -1;
  char line[256];
  while (output && std::fgets(line, sizeof line, output))
  {
    std::sscanf(line, "time_s %lf", &inProcess);
  }
  const int status = output ? pclose(output) : -1;
  const double cli = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("vtkcsg crop (cold process, %s): %.4f s, of which reading, cropping and writing "
              "%.4f s (its time_s), exit %d\n",
    name, cli, inProcess, status);
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak memory of this process: %.1f MiB\n", usage.ru_maxrss / 1024.0);
  std::printf("counts %s\n",
    agree ? "agree with pcl::CropBox and Scene::Contains" : "DISAGREE with the references");
  return agree && status == 0 ? 0 : 1;
}
