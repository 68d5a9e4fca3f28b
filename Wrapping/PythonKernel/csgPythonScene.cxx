// SPDX-License-Identifier: BSD-3-Clause
// vtkcsg._kernel.Scene: CSG trees of primitives from scene files (.csg.json, OpenSCAD's .csg)
// or the tree layout paper's generators; the optimizer, point membership and the exact mesh.
#include "csgPaperScenes.h"
#include "csgPointMembership.h"
#include "csgPythonArrays.h"
#include "csgReferenceRender.h"
#include "csgSceneJSON.h"
#include "csgSceneOpenSCAD.h"
#include "csgTreeOptimizer.h"
#include "csgTreeToMesh.h"

#include <nanobind/stl/array.h>
#include <nanobind/stl/string.h>

#include <filesystem>
#include <string>
#include <vector>

namespace csgpython
{
namespace
{
/** A finalized scene, with the $fn/$fa/$fs of each primitive where an OpenSCAD file gave them. */
struct PythonScene
{
  csg::Scene Tree;
  std::vector<csg::OpenSCADFacets> Facets;
};

bool EndsWith(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

PythonScene ReadScene(const std::string& path)
{
  PythonScene scene;
  std::string error;
  bool ok = false;
  if (EndsWith(path, ".json"))
  {
    ok = csg::ReadSceneJSONFile(path, scene.Tree, &error);
  }
  else if (EndsWith(path, ".csg"))
  {
    ok = csg::ReadSceneOpenSCADFile(path, scene.Tree, &error, &scene.Facets);
  }
  else
  {
    error = path + ": unknown extension (use .csg.json or OpenSCAD's .csg)";
  }
  if (!ok)
  {
    throw nb::value_error(error.c_str());
  }
  return scene;
}

/** The CSG tree OpenSCAD exported for the program `source` (its standard output). */
PythonScene ReadOpenSCADTree(const std::string& tree, const std::string& source)
{
  PythonScene scene;
  std::string error;
  // import() files are relative to the program's folder, as in OpenSCAD.
  const std::string directory = std::filesystem::path(source).parent_path().string();
  if (!csg::ReadSceneOpenSCAD(tree, scene.Tree, &error, &scene.Facets, &directory))
  {
    throw nb::value_error((source + ": its CSG tree as OpenSCAD exports it, " + error).c_str());
  }
  return scene;
}

PythonScene PaperScene(const std::string& name, int size, uint64_t seed)
{
  if (size < 1)
  {
    throw nb::value_error("size must be 1 or more");
  }
  PythonScene scene;
  if (name == "city")
  {
    scene.Tree = csg::MakeCity(size, seed);
  }
  else if (name == "cheese")
  {
    scene.Tree = csg::MakeCheese(size, seed);
  }
  else if (name == "satellites")
  {
    scene.Tree = csg::MakeSatellites(size, seed).Flatten();
  }
  else
  {
    throw nb::value_error(
      ("unknown paper scene '" + name + "' (city, cheese, satellites)").c_str());
  }
  return scene;
}

nb::tuple Optimize(const PythonScene& scene)
{
  csg::TreeOptimizerStatistics s;
  PythonScene optimized;
  {
    nb::gil_scoped_release released;
    optimized.Tree = csg::OptimizeTree(scene.Tree, csg::TreeOptimizerOptions(), &s);
  }
  optimized.Facets = scene.Facets; // the primitives and their ids are the input's
  nb::dict stats;
  stats["nodes_before"] = s.NodesBefore;
  stats["nodes_after"] = s.NodesAfter;
  stats["height_before"] = s.HeightBefore;
  stats["height_after"] = s.HeightAfter;
  stats["sah_before"] = s.SAHBefore;
  stats["sah_after"] = s.SAHAfter;
  stats["seconds"] = s.Seconds;
  return nb::make_tuple(std::move(optimized), stats);
}

nb::ndarray<nb::numpy, uint8_t> Contains(
  const PythonScene& scene, const PointArray& points, int threads)
{
  if (points.shape(1) != 3)
  {
    throw nb::value_error("points must be N x 3");
  }
  std::vector<csg::Vec3> at(points.shape(0));
  for (size_t i = 0; i < at.size(); ++i)
  {
    at[i] = csg::Vec3(points(i, 0), points(i, 1), points(i, 2));
  }
  csg::MembershipOptions options;
  options.NumberOfThreads = threads;
  std::vector<csg::PointClass> classes;
  csg::MembershipCounts counts;
  {
    nb::gil_scoped_release released;
    csg::ClassifyPoints(scene.Tree, at, options, classes, counts);
  }
  std::vector<uint8_t> inside(classes.size());
  for (size_t i = 0; i < inside.size(); ++i)
  {
    inside[i] = classes[i] == csg::PointClass::Inside;
  }
  const size_t n = inside.size();
  return OwningArray(std::move(inside), { n });
}

/** The exact mesh, its polygons (convex: primitive faces, or the boolean's triangles) as
 * triangle fans, each triangle with its polygon's ids. */
nb::dict Mesh(const PythonScene& scene, int resolution, double chordTolerance, int grouping,
  bool openscadFacets, int threads)
{
  if (resolution < 3 || chordTolerance < 0 || grouping < 0 || threads < 0)
  {
    throw nb::value_error("resolution >= 3, chord_tolerance >= 0, grouping >= 0, threads >= 0");
  }
  csg::TreeToMeshOptions options;
  options.Tessellation.Resolution = resolution;
  options.Tessellation.ChordTolerance = chordTolerance;
  if (openscadFacets)
  {
    options.PrimitiveTessellation = csg::OpenSCADTessellations(scene.Facets);
  }
  options.GroupingFactor = grouping;
  options.Boolean.NumberOfThreads = threads;
  csg::TreeToMeshResult r;
  {
    nb::gil_scoped_release released;
    r = csg::TreeToMesh(scene.Tree, options);
  }
  if (!r.Ok)
  {
    throw nb::value_error(r.ErrorMessage.c_str());
  }
  csg::Mesh& m = r.Surface;
  TriangleFans fans = FanTriangulate(m);
  const size_t triangles = fans.FacetOfTriangle.size();
  std::vector<int32_t> primitiveId(triangles), faceId(triangles);
  std::vector<uint8_t> flipped(triangles);
  for (size_t t = 0; t < triangles; ++t)
  {
    const int64_t f = fans.FacetOfTriangle[t];
    primitiveId[t] = r.PrimitiveId[f];
    faceId[t] = r.FaceId[f];
    flipped[t] = r.Flipped[f];
  }
  nb::dict result;
  const size_t points = m.Points.size() / 3;
  result["points"] = OwningArray(std::move(m.Points), { points, 3 });
  result["faces"] = OwningArray(std::move(fans.Triangles), { triangles, 3 });
  result["primitive_id"] = OwningArray(std::move(primitiveId), { triangles });
  result["face_id"] = OwningArray(std::move(faceId), { triangles });
  result["flipped"] = OwningArray(std::move(flipped), { triangles });
  result["booleans"] = r.Booleans;
  result["whole_tree_at_once"] = r.WholeTreeAtOnce;
  result["seconds"] = r.Seconds;
  return result;
}

/** A kernel buffer of `components` per pixel as an image array, row 0 the top row. */
template <typename T>
nb::ndarray<nb::numpy, T> ImageArray(
  const std::vector<T>& values, int width, int height, size_t components)
{
  std::vector<T> flipped(values.size());
  const size_t row = static_cast<size_t>(width) * components;
  for (int j = 0; j < height; ++j)
  {
    std::copy(values.begin() + static_cast<std::ptrdiff_t>(j * row),
      values.begin() + static_cast<std::ptrdiff_t>((j + 1) * row),
      flipped.begin() + static_cast<std::ptrdiff_t>((height - 1 - j) * row));
  }
  const size_t h = static_cast<size_t>(height), w = static_cast<size_t>(width);
  return components == 1 ? OwningArray(std::move(flipped), { h, w })
                         : OwningArray(std::move(flipped), { h, w, components });
}

nb::dict Render(const PythonScene& scene, int width, int height,
  const std::array<double, 3>& position, const std::array<double, 3>& focalPoint,
  const std::array<double, 3>& viewUp, double viewAngle, bool resetCamera,
  const std::array<double, 3>& background, int threads)
{
  if (width < 1 || height < 1 || width > 32768 || height > 32768 || threads < 0 ||
    !(viewAngle > 0 && viewAngle < 180))
  {
    throw nb::value_error("width and height in [1, 32768], 0 < view_angle < 180, threads >= 0");
  }
  csg::ReferenceRenderOptions options;
  options.Width = width;
  options.Height = height;
  options.Camera.Position = csg::Vec3(position.data());
  options.Camera.FocalPoint = csg::Vec3(focalPoint.data());
  options.Camera.ViewUp = csg::Vec3(viewUp.data());
  options.Camera.ViewAngle = viewAngle;
  options.Camera.ResetCamera = resetCamera;
  options.Background = background;
  options.NumberOfThreads = threads;
  csg::ReferenceImage image;
  {
    nb::gil_scoped_release released;
    image = csg::RenderReference(scene.Tree, options);
  }
  if (!image.Ok)
  {
    throw nb::value_error(image.ErrorMessage.c_str());
  }
  nb::dict result;
  result["primitive_id"] = ImageArray(image.PrimitiveId, width, height, 1);
  result["face_id"] = ImageArray(image.FaceId, width, height, 1);
  result["depth"] = ImageArray(image.Depth, width, height, 1);
  result["normal"] = ImageArray(image.Normal, width, height, 3);
  result["rgb"] = ImageArray(image.RGB, width, height, 3);
  result["steps"] = ImageArray(image.Steps, width, height, 1);
  const csg::RenderCamera& c = image.Camera;
  nb::dict camera;
  camera["position"] = nb::make_tuple(c.Position.x, c.Position.y, c.Position.z);
  camera["focal_point"] = nb::make_tuple(c.FocalPoint.x, c.FocalPoint.y, c.FocalPoint.z);
  camera["view_up"] = nb::make_tuple(c.ViewUp.x, c.ViewUp.y, c.ViewUp.z);
  camera["view_angle"] = c.ViewAngle;
  result["camera"] = camera;
  result["milliseconds"] = image.Milliseconds;
  result["warning"] = image.Warning;
  return result;
}
}

void BindScene(nb::module_& m)
{
  nb::class_<PythonScene>(m, "Scene", "A finalized CSG tree of primitives")
    .def_prop_ro("primitives",
      [](const PythonScene& s) { return static_cast<int64_t>(s.Tree.Primitives.size()); })
    .def_prop_ro("height", [](const PythonScene& s) { return s.Tree.Height(); })
    .def("to_json", [](const PythonScene& s) { return csg::WriteSceneJSON(s.Tree); })
    .def("optimize", &Optimize)
    .def("contains", &Contains, nb::arg("points"), nb::arg("threads") = 0)
    .def("mesh", &Mesh, nb::arg("resolution") = 32, nb::arg("chord_tolerance") = 0.0,
      nb::arg("grouping") = 8, nb::arg("openscad_facets") = true, nb::arg("threads") = 0)
    .def("render", &Render, nb::arg("width"), nb::arg("height"), nb::arg("position"),
      nb::arg("focal_point"), nb::arg("view_up"), nb::arg("view_angle"), nb::arg("reset_camera"),
      nb::arg("background"), nb::arg("threads"));
  m.def("read_scene", &ReadScene, nb::arg("path"));
  m.def("read_openscad_tree", &ReadOpenSCADTree, nb::arg("tree"), nb::arg("source"));
  m.def("paper_scene", &PaperScene, nb::arg("name"), nb::arg("size"), nb::arg("seed") = 1);
}
}
