// SPDX-License-Identifier: BSD-3-Clause
// vtkcsg._kernel.visual_hull: the visual hull of numpy masks seen by calibrated cameras
// (vtkcsg/_visual_hull.py is its API), and the camera files and constructions behind it.
// Masks and cameras are checked here, before the kernel sees them; the silhouettes and the
// cones' intersection run without the GIL.
#include "csgCamera.h"
#include "csgSilhouette.h"
#include "csgVisualHull.h"

#include "csgPythonArrays.h"

#include <nanobind/stl/array.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace csgpython
{
namespace
{
using MaskArray = nb::ndarray<const uint8_t, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
using MatrixArray = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;

nb::dict CameraDict(const csg::Camera& camera)
{
  nb::dict d;
  d["K"] = OwningArray(std::vector<double>(camera.K.begin(), camera.K.end()), { 3, 3 });
  d["R"] = OwningArray(std::vector<double>(camera.R.begin(), camera.R.end()), { 3, 3 });
  d["t"] = OwningArray(std::vector<double>(camera.T.begin(), camera.T.end()), { 3 });
  d["width"] = camera.Width;
  d["height"] = camera.Height;
  d["image"] = camera.Image;
  return d;
}

/** Matrix `i` of an N x rows x columns array (or vector `i` of an N x size one). */
template <size_t Size>
std::array<double, Size> MatrixOf(const MatrixArray& a, size_t i, const char* name)
{
  size_t size = 1;
  for (size_t d = 1; d < a.ndim(); ++d)
  {
    size *= a.shape(d);
  }
  if (a.ndim() < 2 || size != Size)
  {
    throw nb::value_error((std::string(name) + " has the wrong shape").c_str());
  }
  std::array<double, Size> m;
  std::copy(a.data() + i * Size, a.data() + (i + 1) * Size, m.begin());
  return m;
}

std::vector<nb::dict> ReadCameras(const std::string& path)
{
  std::vector<csg::Camera> cameras;
  std::string error;
  if (!csg::ReadCameraFile(path, cameras, &error))
  {
    throw nb::value_error(error.c_str());
  }
  std::vector<nb::dict> result;
  for (const csg::Camera& camera : cameras)
  {
    result.push_back(CameraDict(camera));
  }
  return result;
}

nb::dict CameraFromProjection(const MatrixArray& projection)
{
  if (projection.ndim() != 2 || projection.shape(0) != 3 || projection.shape(1) != 4)
  {
    throw nb::value_error("the projection matrix must be 3 x 4");
  }
  std::array<double, 12> p;
  std::copy(projection.data(), projection.data() + 12, p.begin());
  csg::Camera camera;
  std::string error;
  if (!csg::CameraFromProjectionMatrix(p, camera, &error))
  {
    throw nb::value_error(error.c_str());
  }
  return CameraDict(camera);
}

nb::dict LookAtCamera(const std::array<double, 3>& eye, const std::array<double, 3>& target,
  const std::array<double, 3>& up, double focalPixels, int width, int height)
{
  if (!(focalPixels > 0) || width < 1 || height < 1)
  {
    throw nb::value_error("focal > 0, width >= 1, height >= 1");
  }
  return CameraDict(csg::MakeLookAtCamera(csg::Vec3(eye.data()), csg::Vec3(target.data()),
    csg::Vec3(up.data()), focalPixels, width, height));
}

nb::dict VisualHull(const std::vector<MaskArray>& masks, const MatrixArray& K, const MatrixArray& R,
  const MatrixArray& t, const std::vector<std::array<int, 2>>& sizes,
  const std::vector<double>& box, double nearDepth, double farDepth,
  const csg::SilhouetteOptions& silhouetteOptions, int threads)
{
  const size_t views = masks.size();
  if (views == 0)
  {
    throw nb::value_error("give one or more masks, each with its camera");
  }
  if (K.shape(0) != views || R.shape(0) != views || t.shape(0) != views || sizes.size() != views)
  {
    throw nb::value_error((std::to_string(views) + " masks for " + std::to_string(K.shape(0)) +
      " cameras: give one camera per mask")
                            .c_str());
  }
  if (threads < 0)
  {
    throw nb::value_error("threads must be 0 (all) or more");
  }
  std::vector<csg::Camera> cameras(views);
  for (size_t i = 0; i < views; ++i)
  {
    csg::Camera& camera = cameras[i];
    camera.K = MatrixOf<9>(K, i, "K");
    camera.R = MatrixOf<9>(R, i, "R");
    camera.T = MatrixOf<3>(t, i, "t");
    camera.Width = sizes[i][0];
    camera.Height = sizes[i][1];
    const int width = static_cast<int>(masks[i].shape(1)),
              height = static_cast<int>(masks[i].shape(0));
    if (camera.Width > 0 && (camera.Width != width || camera.Height != height))
    {
      throw nb::value_error(("view " + std::to_string(i) + ": the mask is " +
        std::to_string(width) + "x" + std::to_string(height) + ", the camera's " +
        std::to_string(camera.Width) + "x" + std::to_string(camera.Height))
                              .c_str());
    }
  }
  csg::VisualHullOptions options;
  options.UseBoundingBox = !box.empty();
  if (options.UseBoundingBox)
  {
    if (box.size() != 6)
    {
      throw nb::value_error("box must be (xmin, ymin, zmin, xmax, ymax, zmax)");
    }
    std::copy(box.begin(), box.begin() + 3, options.BoxMin);
    std::copy(box.begin() + 3, box.end(), options.BoxMax);
    for (int a = 0; a < 3; ++a)
    {
      if (!(options.BoxMin[a] < options.BoxMax[a]) ||
        !std::isfinite(options.BoxMax[a] - options.BoxMin[a]))
      {
        throw nb::value_error("box must be finite, each minimum below its maximum");
      }
    }
  }
  options.NearDepth = nearDepth;
  options.FarDepth = farDepth;
  options.Boolean.NumberOfThreads = threads;

  csg::VisualHullResult r;
  double silhouetteSeconds = 0;
  std::string error;
  {
    nb::gil_scoped_release released;
    const auto start = std::chrono::steady_clock::now();
    std::vector<csg::Silhouette> silhouettes(views);
    for (size_t i = 0; i < views && error.empty(); ++i)
    {
      // SilhouetteMask only reads its input (a view of the caller's array, not a copy).
      const cv::Mat image(static_cast<int>(masks[i].shape(0)), static_cast<int>(masks[i].shape(1)),
        CV_8UC1, const_cast<uint8_t*>(masks[i].data()));
      std::string problem;
      if (!csg::ExtractSilhouette(csg::SilhouetteMask(image, cv::Mat(), silhouetteOptions),
            silhouetteOptions, silhouettes[i], &problem))
      {
        error = "view " + std::to_string(i) + ": " + problem;
      }
    }
    silhouetteSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (error.empty())
    {
      r = csg::ComputeVisualHull(cameras, silhouettes, options);
      error = r.Ok ? "" : r.ErrorMessage;
    }
  }
  if (!error.empty())
  {
    throw nb::value_error(error.c_str());
  }
  TriangleFans fans = FanTriangulate(r.Hull);
  const size_t triangles = fans.FacetOfTriangle.size();
  std::vector<int32_t> coneIndex(triangles);
  for (size_t i = 0; i < triangles; ++i)
  {
    coneIndex[i] = r.ConeIndex[fans.FacetOfTriangle[i]];
  }
  const csg::VisualHullStatistics& s = r.Statistics;
  nb::dict stats = BooleanStatistics(s.Boolean);
  stats["cones"] = s.Cones;
  stats["cone_facets"] = s.ConeFacets;
  stats["silhouette_s"] = silhouetteSeconds;
  stats["cone_s"] = s.ConeSeconds;
  stats["boolean_s"] = s.BooleanSeconds;
  nb::dict result;
  const size_t points = r.Hull.Points.size() / 3;
  result["points"] = OwningArray(std::move(r.Hull.Points), { points, 3 });
  result["faces"] = OwningArray(std::move(fans.Triangles), { triangles, 3 });
  result["cone_index"] = OwningArray(std::move(coneIndex), { triangles });
  result["stats"] = stats;
  return result;
}
}

void BindVisualHull(nb::module_& m)
{
  nb::class_<csg::SilhouetteOptions>(m, "SilhouetteOptions")
    .def(nb::init<>())
    .def_rw("threshold", &csg::SilhouetteOptions::Threshold)
    .def_rw("invert", &csg::SilhouetteOptions::Invert)
    .def_rw("open_size", &csg::SilhouetteOptions::OpenSize)
    .def_rw("close_size", &csg::SilhouetteOptions::CloseSize)
    .def_rw("tolerance", &csg::SilhouetteOptions::Tolerance)
    .def_rw("minimum_area", &csg::SilhouetteOptions::MinimumArea);
  m.def("read_cameras", &ReadCameras, nb::arg("path"));
  m.def("camera_from_projection", &CameraFromProjection, nb::arg("projection"));
  m.def("look_at_camera", &LookAtCamera, nb::arg("eye"), nb::arg("target"), nb::arg("up"),
    nb::arg("focal"), nb::arg("width"), nb::arg("height"));
  m.def("visual_hull", &VisualHull, nb::arg("masks"), nb::arg("K"), nb::arg("R"), nb::arg("t"),
    nb::arg("sizes"), nb::arg("box"), nb::arg("near"), nb::arg("far"), nb::arg("silhouette"),
    nb::arg("threads"));
}
}
