// SPDX-License-Identifier: BSD-3-Clause
// The visual hull's image files (OpenCV's imgcodecs): silhouettes read from images, synthetic
// views written as masks. The pip package takes masks as arrays and leaves this file out.
#include "csgSilhouette.h"
#include "csgSyntheticViews.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>

namespace csg
{
namespace
{
bool Fail(const std::string& message, std::string* error)
{
  if (error)
  {
    *error = message;
  }
  return false;
}
}

bool ReadSilhouette(const std::string& imagePath, const std::string& backgroundPath,
  const SilhouetteOptions& options, Silhouette& silhouette, std::string* error)
{
  // imread would also warn on stderr about a missing file.
  if (!std::filesystem::is_regular_file(imagePath))
  {
    return Fail(imagePath + ": cannot read the image", error);
  }
  const cv::Mat image = cv::imread(imagePath, cv::IMREAD_COLOR);
  if (image.empty())
  {
    return Fail(imagePath + ": cannot read the image", error);
  }
  cv::Mat background;
  if (!backgroundPath.empty())
  {
    background = cv::imread(backgroundPath, cv::IMREAD_COLOR);
    if (background.size() != image.size())
    {
      return Fail(backgroundPath + ": cannot read it, or not the size of " + imagePath, error);
    }
  }
  std::string problem;
  return ExtractSilhouette(
           SilhouetteMask(image, background, options), options, silhouette, &problem) ||
    Fail(imagePath + ": " + problem, error);
}

bool WriteSyntheticViews(
  const Mesh& mesh, std::vector<Camera>& cameras, const std::string& folder, std::string* error)
{
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "view%03zu.png", i);
    cameras[i].Image = name;
    cv::Mat mask;
    std::string problem;
    if (!RasterizeMask(mesh, cameras[i], mask, &problem))
    {
      return Fail(std::string(name) + ": " + problem, error);
    }
    if (!cv::imwrite(folder + "/" + name, mask))
    {
      return Fail(folder + "/" + name + ": cannot write", error);
    }
  }
  return WriteCamerasJSONFile(folder + "/cameras.json", cameras, error);
}
}
