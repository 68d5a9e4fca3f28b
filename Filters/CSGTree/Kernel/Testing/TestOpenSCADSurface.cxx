// SPDX-License-Identifier: BSD-3-Clause
// surface() as OpenSCAD 2021 builds it: a .dat grid (comments, blank lines) and a PNG (written
// here by libpng) mesh closed to the volume of the heights above the floor (four triangles a
// cell about its mean: exactly the corners' mean for one cell), centred, placed by a multmatrix,
// the PNG's top row at the largest y, invert as OpenSCAD computes it; a missing file, a single
// row, an unreadable PNG and a model read from text are one error each.
#include "csgOpenSCADCheck.h"
#include "csgTestCheck.h"
#include "csgTreeToMesh.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace
{
/** The closed mesh of the model in `folder`/model.csg, or an empty one with `error` set. */
csg::Mesh MeshOf(const std::filesystem::path& folder, const std::string& model, std::string& error)
{
  std::ofstream(folder / "model.csg") << model << "\n";
  csg::Scene scene;
  std::vector<csg::OpenSCADFacets> facets;
  if (!csg::ReadSceneOpenSCADFile((folder / "model.csg").string(), scene, &error, &facets) ||
    scene.Root < 0)
  {
    return csg::Mesh();
  }
  const csg::TreeToMeshResult r = csg::TreeToMesh(scene, csg::TreeToMeshOptions());
  error = r.Ok ? "" : r.ErrorMessage;
  return r.Ok ? r.Surface : csg::Mesh();
}

/** Whether the mesh has the point (x, y) at height z (to rounding: luminance in doubles). */
bool HasPoint(const csg::Mesh& m, double x, double y, double z)
{
  for (size_t i = 0; i < m.Points.size(); i += 3)
  {
    if (m.Points[i] == x && m.Points[i + 1] == y && std::abs(m.Points[i + 2] - z) < 1e-9)
    {
      return true;
    }
  }
  return false;
}
}

int main()
{
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("csgTestOpenSCADSurface-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  std::string error;

  // One cell of heights 1 2 / 3 4: the floor at 0, the volume the corners' mean.
  std::ofstream(folder / "cell.dat") << "# heights\n  1 2\n\n3\t4\n";
  csg::Mesh m = MeshOf(folder, "surface(file = \"cell.dat\");", error);
  CSG_CHECK(error.empty() && std::abs(csg::MeshVolume(m) - 2.5) < 1e-12, "one cell: %.12g %s",
    csg::MeshVolume(m), error.c_str());
  // 3 x 2 heights with a negative one: the floor at -3; each cell's volume is its corners'
  // mean over the floor; centred, then scaled by 2 in x and moved up by 10.
  std::ofstream(folder / "grid.dat") << "0 1 2\n-2 5 3\n";
  m = MeshOf(folder,
    "multmatrix([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 10], [0, 0, 0, 1]]) "
    "surface(file = \"grid.dat\", center = true);",
    error);
  const double grid = ((0 + 1 - 2 + 5) / 4.0 + 3) + ((1 + 2 + 5 + 3) / 4.0 + 3);
  CSG_CHECK(error.empty() && std::abs(csg::MeshVolume(m) - 2 * grid) < 1e-12 &&
      HasPoint(m, -2, -0.5, 10) && HasPoint(m, 2, 0.5, 13) && HasPoint(m, 0, 0.5, 15) &&
      HasPoint(m, 2, -0.5, 7),
    "centred grid: %.12g against %.12g %s", csg::MeshVolume(m), 2 * grid, error.c_str());

  // A 2 x 2 grey PNG: heights 100 / 255 of the grey, its top row at y = 1.
  const png_byte grey[4] = { 0, 255, 51, 102 }; // top row, then bottom row
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = image.height = 2;
  image.format = PNG_FORMAT_GRAY;
  CSG_CHECK(png_image_write_to_file(
              &image, (folder / "grey.png").string().c_str(), 0, grey, 0, nullptr) != 0,
    "writing the PNG");
  m = MeshOf(folder, "surface(file = \"grey.png\");", error);
  const double z[4] = { 0, 100, 20, 40 };
  CSG_CHECK(error.empty() &&
      std::abs(csg::MeshVolume(m) - ((0 + 100 + 20 + 40) / 4.0 + 1)) < 1e-9 &&
      HasPoint(m, 1, 1, z[1]) && HasPoint(m, 0, 0, z[2]),
    "PNG: volume %.12g %s", csg::MeshVolume(m), error.c_str());
  // invert: OpenSCAD 2021 takes 1 minus the luminance on its 0..255 scale.
  m = MeshOf(folder, "surface(file = \"grey.png\", invert = true);", error);
  double inverted[4], lowest = 0, sum = 0;
  for (int k = 0; k < 4; ++k)
  {
    inverted[k] = 100.0 / 255 * (1 - grey[k]);
    lowest = std::min(lowest, inverted[k] - 1);
    sum += inverted[k];
  }
  CSG_CHECK(error.empty() && std::abs(csg::MeshVolume(m) - (sum / 4 - lowest)) < 1e-9,
    "inverted PNG: volume %.12g, expected %.12g %s", csg::MeshVolume(m), sum / 4 - lowest,
    error.c_str());

  // Errors, each naming the module and the file.
  std::ofstream(folder / "row.dat") << "1 2 3\n";
  std::ofstream(folder / "broken.png") << "\x89PNG\r\n\x1a\n not an image";
  const std::pair<const char*, const char*> refused[] = {
    { "surface(file = \"nowhere.dat\");", "nowhere.dat': not found" },
    { "surface(file = \"row.dat\");", "row.dat': needs a grid of at least 2 x 2 heights" },
    { "surface(file = \"broken.png\");", "broken.png': not a readable PNG image" },
    { "surface(center = true);", "line 1, column 1: surface: needs file = \"...\"" },
  };
  for (const auto& [model, says] : refused)
  {
    m = MeshOf(folder, model, error);
    CSG_CHECK(error.find(says) != std::string::npos && m.GetNumberOfFacets() == 0, "%s: %s", model,
      error.c_str());
  }
  csgtest::CheckOpenSCADRefused("surface without a folder", "surface(file = \"cell.dat\");",
    "surface: only in a model read from a file");
  std::filesystem::remove_all(folder);
  return csgtest::Finish("TestOpenSCADSurface");
}
