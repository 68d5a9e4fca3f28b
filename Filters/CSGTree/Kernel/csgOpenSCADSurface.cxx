// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADSurface.h"

#include "csgOpenSCADMeshNodes.h"
#include "csgScene.h"

#include <png.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

namespace csg
{
namespace openscad
{
namespace
{
/** Heights by (row, column), as OpenSCAD's img_data_t: absent cells read as 0. */
using Heights = std::map<std::pair<int, int>, double>;

Heights ReadDat(std::istream& in)
{
  Heights heights;
  int row = 0;
  for (std::string text; std::getline(in, text);)
  {
    const size_t begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string::npos || text[begin] == '#')
    {
      continue;
    }
    std::istringstream words(text.substr(begin));
    int column = 0;
    for (std::string word; words >> word; ++column)
    {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end != word.c_str() + word.size())
      {
        return heights; // OpenSCAD stops at an illegal value
      }
      heights[{ row, column }] = v;
    }
    ++row;
  }
  return heights;
}

/** A PNG's heights, or false when libpng cannot read it. */
bool ReadPng(const std::string& path, bool invert, Heights& heights)
{
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
  {
    return false;
  }
  image.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr))
  {
    png_image_free(&image);
    return false;
  }
  const int width = static_cast<int>(image.width), height = static_cast<int>(image.height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const png_byte* p = &pixels[4 * (static_cast<size_t>(y) * width + x)];
      const double luminance = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      heights[{ height - 1 - y, x }] = 100.0 / 255 * (invert ? 1 - luminance : luminance);
    }
  }
  return true;
}

bool IsPng(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  png_byte signature[8] = {};
  return in.read(reinterpret_cast<char*>(signature), 8) && png_sig_cmp(signature, 0, 8) == 0;
}

/** OpenSCAD's polygons, each as its points, the grid's mesh built from them. */
class Builder
{
public:
  explicit Builder(const double transform[12])
    : Transform(transform)
  {
  }

  /** A polygon through `corners` in order, or reversed (OpenSCAD's insert_vertex). */
  void Add(std::initializer_list<Vec3> corners, bool reversed = false)
  {
    std::vector<Vec3> points(corners);
    this->Add(points, reversed);
  }
  void Add(std::vector<Vec3> points, bool reversed)
  {
    if (reversed)
    {
      std::reverse(points.begin(), points.end());
    }
    std::vector<int32_t> ids;
    for (const Vec3& p : points)
    {
      const auto [at, added] = this->Ids.emplace(std::make_tuple(p.x, p.y, p.z), 0);
      if (added)
      {
        const Vec3 w = TransformPoint(this->Transform, p);
        at->second = this->Surface.AddPoint(w.x, w.y, w.z);
      }
      ids.push_back(at->second);
    }
    this->Surface.AddFacet(ids.begin(), ids.end());
  }

  Mesh Surface;

private:
  const double* Transform;
  std::map<std::tuple<double, double, double>, int32_t> Ids;
};
}

std::shared_ptr<const MeshLeaf> HeightMap(const Arguments& args, const std::string& directory,
  const double transform[12], int line, int column)
{
  const Value* file = nullptr;
  const std::filesystem::path path = NodeFile(args, directory, "surface", line, column, file, true);
  const std::string named = "surface: '" + path.string() + "'";
  const bool center = args.Flag("center", 1), invert = args.Flag("invert", 2);
  Heights heights;
  if (IsPng(path.string()))
  {
    if (!ReadPng(path.string(), invert, heights))
    {
      Fail(file->Line, file->Column, named + ": not a readable PNG image");
    }
  }
  else
  {
    std::ifstream in(path);
    heights = ReadDat(in);
  }
  int rows = 0, columns = 0;
  double bottom = 0;
  for (const auto& [cell, v] : heights)
  {
    rows = std::max(rows, cell.first + 1);
    columns = std::max(columns, cell.second + 1);
    bottom = std::min(bottom, v - 1);
  }
  if (rows < 2 || columns < 2)
  {
    Fail(file->Line, file->Column, named + ": needs a grid of at least 2 x 2 heights");
  }
  const double ox = center ? -(columns - 1) / 2.0 : 0, oy = center ? -(rows - 1) / 2.0 : 0;
  auto at = [&](int i, int j) { return heights[{ i, j }]; };
  auto top = [&](int i, int j) { return Vec3(ox + j, oy + i, at(i, j)); };
  auto low = [&](int i, int j) { return Vec3(ox + j, oy + i, bottom); };

  // The polygons of OpenSCAD's SurfaceNode::createGeometry, in its order and orientation.
  Builder mesh(transform);
  for (int i = 1; i < rows; ++i)
  {
    for (int j = 1; j < columns; ++j)
    {
      const Vec3 middle(ox + j - 0.5, oy + i - 0.5,
        (at(i - 1, j - 1) + at(i - 1, j) + at(i, j - 1) + at(i, j)) / 4);
      mesh.Add({ top(i - 1, j - 1), top(i - 1, j), middle });
      mesh.Add({ top(i - 1, j), top(i, j), middle });
      mesh.Add({ top(i, j), top(i, j - 1), middle });
      mesh.Add({ top(i, j - 1), top(i - 1, j - 1), middle });
    }
  }
  for (int i = 1; i < rows; ++i)
  {
    mesh.Add({ low(i - 1, 0), top(i - 1, 0), top(i, 0), low(i, 0) });
    mesh.Add({ low(i - 1, columns - 1), top(i - 1, columns - 1), top(i, columns - 1),
               low(i, columns - 1) },
      true);
  }
  for (int j = 1; j < columns; ++j)
  {
    mesh.Add({ low(0, j - 1), top(0, j - 1), top(0, j), low(0, j) }, true);
    mesh.Add({ low(rows - 1, j - 1), top(rows - 1, j - 1), top(rows - 1, j), low(rows - 1, j) });
  }
  std::vector<Vec3> floor;
  for (int j = 0; j < columns - 1; ++j)
  {
    floor.push_back(low(0, j));
  }
  for (int i = 0; i < rows - 1; ++i)
  {
    floor.push_back(low(i, columns - 1));
  }
  for (int j = columns - 1; j > 0; --j)
  {
    floor.push_back(low(rows - 1, j));
  }
  for (int i = rows - 1; i > 0; --i)
  {
    floor.push_back(low(i, 0));
  }
  mesh.Add(floor, true);

  std::string problem;
  auto leaf = MeshLeaf::Make(std::move(mesh.Surface), &problem);
  if (!leaf)
  {
    Fail(file->Line, file->Column, named + ": " + problem);
  }
  return leaf;
}
}
}
