// SPDX-License-Identifier: BSD-3-Clause
#include "csgVolumetricBoolean.h"

#include "csgGeometry.h"
#include "csgProgress.h"
#include "csgResultCheck.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <openvdb/tree/LeafManager.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

namespace csg
{
namespace
{
// The narrow band on each side of a surface, in voxels: OpenVDB's default for level sets.
constexpr float HalfWidth = 3.0f;

/** OpenVDB's interrupter, raised by the abort flag. */
struct Interrupter
{
  const std::atomic<bool>& Abort;
  void start(const char* = nullptr) {}
  void end() {}
  bool wasInterrupted(int = -1) const { return this->Abort; }
};

openvdb::FloatGrid::Ptr LevelSet(
  const Mesh& mesh, const openvdb::math::Transform& xform, const std::atomic<bool>& abort)
{
  std::vector<openvdb::Vec3s> points(static_cast<size_t>(mesh.GetNumberOfPoints()));
  for (size_t p = 0; p < points.size(); ++p)
  {
    points[p] = openvdb::Vec3s(static_cast<float>(mesh.Points[3 * p]),
      static_cast<float>(mesh.Points[3 * p + 1]), static_cast<float>(mesh.Points[3 * p + 2]));
  }
  std::vector<openvdb::Vec3I> triangles;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t first = mesh.FacetOffsets[f];
    for (int64_t k = first + 1; k + 1 < mesh.FacetOffsets[f + 1]; ++k)
    {
      triangles.emplace_back(static_cast<openvdb::Index32>(mesh.FacetVertices[first]),
        static_cast<openvdb::Index32>(mesh.FacetVertices[k]),
        static_cast<openvdb::Index32>(mesh.FacetVertices[k + 1]));
    }
  }
  Interrupter interrupter{ abort };
  return openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(
    interrupter, xform, points, triangles, HalfWidth);
}

/** f of the inputs' signs at one voxel, and the distance to the nearest surface whose flip
 * changes it (and which input that is): the result's signed distance. */
struct Combiner
{
  const BooleanFunction& F;
  float Band;

  float Value(const std::vector<float>& d, IndicatorVector& bits, int* nearest = nullptr) const
  {
    for (size_t i = 0; i < d.size(); ++i)
    {
      bits.Set(static_cast<int>(i), d[i] < 0);
    }
    const bool inside = this->F.Evaluate(bits);
    float distance = this->Band;
    for (size_t i = 0; i < d.size(); ++i)
    {
      const int k = static_cast<int>(i);
      if (std::fabs(d[i]) >= distance)
      {
        continue;
      }
      bits.Set(k, !bits.Get(k));
      if (this->F.Evaluate(bits) != inside)
      {
        distance = std::fabs(d[i]);
        if (nearest)
        {
          *nearest = k;
        }
      }
      bits.Set(k, !bits.Get(k));
    }
    return inside ? -distance : distance;
  }
};

double SignedVolume(const std::vector<openvdb::Vec3s>& p, const std::vector<openvdb::Vec3I>& t)
{
  double volume = 0;
  for (const openvdb::Vec3I& tri : t)
  {
    const openvdb::Vec3d a = p[tri[0]], b = p[tri[1]], c = p[tri[2]];
    volume += a.dot(b.cross(c)) / 6;
  }
  return volume;
}
}

NaryBooleanResult ComputeVolumetricBoolean(
  const std::vector<Mesh>& inputs, const BooleanFunction& f, const VolumetricOptions& options)
{
  const auto start = std::chrono::steady_clock::now();
  openvdb::initialize();
  NaryBooleanResult result;
  Box box;
  for (const Mesh& mesh : inputs)
  {
    for (size_t k = 0; k + 2 < mesh.Points.size(); k += 3)
    {
      box.Add(Vec3(mesh.Points[k], mesh.Points[k + 1], mesh.Points[k + 2]));
    }
  }
  if (box.Empty() || !std::isfinite(box.Diagonal()))
  {
    result.ErrorMessage = "the inputs have no finite points";
    return result;
  }
  const double voxel = options.VoxelSize > 0 ? options.VoxelSize : box.Diagonal() / AutomaticVoxels;
  if (!(voxel > 0) || box.Diagonal() / voxel > 1 << 20)
  {
    result.ErrorMessage = "a voxel of " + std::to_string(voxel) + " for a box of diagonal " +
      std::to_string(box.Diagonal()) + " is too small (over 2^20 voxels across)";
    return result;
  }
  const openvdb::math::Transform::Ptr xform =
    openvdb::math::Transform::createLinearTransform(voxel);
  const int n = static_cast<int>(inputs.size());
  std::atomic<bool> abort{ false };
  std::atomic<int> done{ 0 };
  std::vector<openvdb::FloatGrid::Ptr> grids(inputs.size());
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::FloatGrid::Ptr combined;
  int leaked = -1;
  const Combiner combiner{ f, HalfWidth * static_cast<float>(voxel) };
  const bool finished = RunWithProgress(
    WorkerThreads(options.NumberOfThreads), options.Progress, abort,
    [&] { return std::min(0.99, done.load() / (n + 2.0)); },
    [&] {
      // Each input's level set, then the result's on the union of their bands.
      tbb::parallel_for(0, n, [&](int i) {
        grids[i] = LevelSet(inputs[i], *xform, abort);
        ++done;
      });
      if (abort)
      {
        return;
      }
      // An input with facets but no voxel inside was flooded from outside through a hole
      // wider than the voxels hold: its solid is lost, and the result would be wrong.
      for (int i = 0; i < n; ++i)
      {
        bool inside = false;
        for (auto v = grids[i]->cbeginValueOn(); v && !inside; ++v)
        {
          inside = *v < 0;
        }
        if (!inside && inputs[i].GetNumberOfFacets() > 0 && leaked < 0)
        {
          leaked = i;
        }
      }
      if (leaked >= 0)
      {
        return;
      }
      combined = openvdb::FloatGrid::create(combiner.Band);
      combined->setTransform(xform);
      combined->setGridClass(openvdb::GRID_LEVEL_SET);
      for (const openvdb::FloatGrid::Ptr& grid : grids)
      {
        combined->tree().topologyUnion(grid->tree());
      }
      openvdb::tree::LeafManager<openvdb::FloatTree> leaves(combined->tree());
      tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        std::vector<float> d(grids.size());
        std::vector<std::pair<int, const openvdb::FloatTree::LeafNodeType*>> near;
        IndicatorVector bits(n);
        for (auto leaf = range.begin(); leaf; ++leaf)
        {
          // Inputs without a leaf here have one value over it (inside or outside, a band
          // away); only the others are read voxel by voxel.
          near.clear();
          for (int i = 0; i < n; ++i)
          {
            const openvdb::FloatTree& tree = grids[i]->tree();
            if (const auto* own = tree.probeConstLeaf(leaf->origin()))
            {
              near.emplace_back(i, own);
            }
            else
            {
              d[i] = tree.getValue(leaf->origin());
            }
          }
          for (auto v = leaf->beginValueOn(); v; ++v)
          {
            for (const auto& [i, own] : near)
            {
              d[i] = own->getValue(v.pos());
            }
            v.setValue(combiner.Value(d, bits));
          }
        }
      });
      openvdb::tools::signedFloodFill(combined->tree());
      ++done;
      openvdb::tools::volumeToMesh(*combined, points, triangles, quads, 0.0, 0.0, true);
      ++done;
    });
  if (!finished)
  {
    result.ErrorMessage = "aborted";
    return result;
  }
  if (leaked >= 0)
  {
    result.ErrorMessage = "input " + std::to_string(leaked) + " encloses no voxel of " +
      std::to_string(voxel) +
      ": it is open by more than about two voxels (a larger voxel closes "
      "smaller holes)";
    return result;
  }
  // Quads (not planar) as two triangles each, facing out of the solid.
  for (const openvdb::Vec4I& q : quads)
  {
    triangles.emplace_back(q[0], q[1], q[2]);
    triangles.emplace_back(q[0], q[2], q[3]);
  }
  if (SignedVolume(points, triangles) < 0)
  {
    for (openvdb::Vec3I& t : triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
  result.Points.reserve(3 * points.size());
  for (const openvdb::Vec3s& p : points)
  {
    result.Points.insert(result.Points.end(), { p[0], p[1], p[2] });
  }
  // Provenance: the input whose surface that matters is nearest each triangle's centroid.
  std::vector<float> d(inputs.size());
  IndicatorVector bits(n);
  for (const openvdb::Vec3I& t : triangles)
  {
    result.PolygonVertices.insert(result.PolygonVertices.end(), { t[0], t[1], t[2] });
    result.PolygonOffsets.push_back(static_cast<int64_t>(result.PolygonVertices.size()));
    const openvdb::Vec3d centroid =
      (openvdb::Vec3d(points[t[0]]) + points[t[1]] + points[t[2]]) / 3;
    for (int i = 0; i < n; ++i)
    {
      d[i] = openvdb::tools::BoxSampler::sample(grids[i]->tree(), xform->worldToIndex(centroid));
    }
    int nearest = 0;
    combiner.Value(d, bits, &nearest);
    result.InputIndex.push_back(nearest);
    result.InputCellId.push_back(-1);
    result.Flipped.push_back(0);
  }
  const std::string failed = CheckClosedOriented(
    static_cast<int64_t>(points.size()), result.PolygonOffsets, result.PolygonVertices);
  if (!failed.empty())
  {
    result = NaryBooleanResult();
    result.ErrorMessage = "the volumetric result failed its own check (" + failed +
      "): no output rather than a wrong one";
    return result;
  }
  NaryBooleanStatistics& s = result.Statistics;
  s.VoxelSize = voxel;
  s.ErrorEstimate = 0.5 * std::sqrt(3.0) * voxel;
  s.Threads = WorkerThreads(options.NumberOfThreads);
  for (const Mesh& mesh : inputs)
  {
    s.InputFacets += mesh.GetNumberOfFacets();
  }
  s.TotalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.Ok = true;
  return result;
}
}
