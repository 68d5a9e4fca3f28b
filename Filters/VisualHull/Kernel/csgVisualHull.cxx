// SPDX-License-Identifier: BSD-3-Clause
#include "csgVisualHull.h"

#include "csgPaperCases.h"
#include "csgSilhouetteCone.h"

#include <chrono>

namespace csg
{
namespace
{
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

VisualHullResult IntersectCones(const std::vector<Mesh>& cones, const NaryBooleanOptions& options)
{
  VisualHullResult result;
  result.Statistics.Cones = static_cast<int>(cones.size());
  for (const Mesh& cone : cones)
  {
    result.Statistics.ConeFacets += cone.GetNumberOfFacets();
  }
  ParseError parseError;
  const auto f =
    BooleanFunction::Parse("intersection", static_cast<int>(cones.size()), &parseError);
  if (!f)
  {
    result.ErrorMessage =
      "intersection of " + std::to_string(cones.size()) + " inputs: " + parseError.Message;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  NaryBooleanResult hull = ComputeNaryBoolean(cones, *f, options);
  result.Statistics.BooleanSeconds = SecondsSince(start);
  result.Statistics.Boolean = hull.Statistics;
  if (!hull.Ok)
  {
    result.ErrorMessage = hull.ErrorMessage;
    return result;
  }
  result.Hull.Points = std::move(hull.Points);
  result.Hull.FacetOffsets = std::move(hull.PolygonOffsets);
  result.Hull.FacetVertices = std::move(hull.PolygonVertices);
  result.ConeIndex = std::move(hull.InputIndex);
  result.Ok = true;
  return result;
}

VisualHullResult ComputeVisualHull(const std::vector<Camera>& cameras,
  const std::vector<Silhouette>& silhouettes, const VisualHullOptions& options)
{
  VisualHullResult result;
  if (cameras.size() != silhouettes.size() || cameras.empty())
  {
    result.ErrorMessage = std::to_string(cameras.size()) + " cameras for " +
      std::to_string(silhouettes.size()) + " silhouettes";
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<Mesh> cones(cameras.size());
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    double nearDepth = options.NearDepth, farDepth = options.FarDepth;
    std::string problem;
    if ((options.UseBoundingBox &&
          !BoxDepthRange(
            cameras[i], options.BoxMin, options.BoxMax, nearDepth, farDepth, &problem)) ||
      !MakeSilhouetteCone(cameras[i], silhouettes[i], nearDepth, farDepth, cones[i], &problem))
    {
      result.ErrorMessage = "view " + std::to_string(i) + " (" + cameras[i].Image + "): " + problem;
      return result;
    }
  }
  if (options.UseBoundingBox)
  {
    cones.push_back(MakeBox(options.BoxMin, options.BoxMax));
  }
  const double coneSeconds = SecondsSince(start);
  result = IntersectCones(cones, options.Boolean);
  result.Statistics.Cones = static_cast<int>(cameras.size());
  result.Statistics.ConeSeconds = coneSeconds;
  return result;
}
}
