// SPDX-License-Identifier: BSD-3-Clause
// Pinhole camera: projection / back-projection round trip, P = K [R | t], the JSON and
// Middlebury camera files (written here), and the messages for malformed files.
#include "csgCamera.h"
#include "csgTestCheck.h"
#include "csgTestRandom.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

namespace
{
bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

/** A camera with skew, unequal focal lengths and an off-centre principal point. */
csg::Camera GeneralCamera()
{
  csg::Camera c =
    csg::MakeLookAtCamera({ 2.5, -1.2, 1.7 }, { 0.1, 0.2, -0.1 }, { 0, 0, 1 }, 1, 0, 0);
  c.K = { 812.5, 1.5, 305.25, 0, 790.0, 247.75, 0, 0, 1 };
  c.Width = 640;
  c.Height = 480;
  c.Image = "general.png";
  return c;
}

void TestRoundTrip()
{
  const csg::Camera camera = GeneralCamera();
  std::string error;
  CSG_CHECK(csg::ValidateCamera(camera, &error), "%s", error.c_str());
  const auto p = camera.ProjectionMatrix();
  std::mt19937_64 random(7);
  double worstPixel = 0, worstDepth = 0, worstMatrix = 0;
  for (int i = 0; i < 1000; ++i)
  {
    const double u = csgtest::Uniform(random, -50, 700), v = csgtest::Uniform(random, -50, 700),
                 d = csgtest::Uniform(random, 0.5, 20);
    const csg::Vec3 x = camera.BackProject(u, v, d);
    double pu = 0, pv = 0;
    CSG_CHECK(camera.Project(x, pu, pv), "point %d not in front", i);
    worstPixel = std::max({ worstPixel, std::abs(pu - u), std::abs(pv - v) });
    worstDepth = std::max(worstDepth, std::abs(camera.ToCamera(x).z - d));
    // P [X; 1] = d (u, v, 1).
    for (int r = 0; r < 3; ++r)
    {
      const double h = p[4 * r] * x.x + p[4 * r + 1] * x.y + p[4 * r + 2] * x.z + p[4 * r + 3];
      const double expected = d * (r == 0 ? u : r == 1 ? v : 1);
      worstMatrix = std::max(worstMatrix, std::abs(h - expected) / (std::abs(expected) + 1));
    }
  }
  CSG_CHECK(worstPixel < 1e-9, "back-projection round trip off by %g px", worstPixel);
  CSG_CHECK(worstDepth < 1e-12, "depth off by %g", worstDepth);
  CSG_CHECK(worstMatrix < 1e-12, "K[R|t] off by %g", worstMatrix);
  CSG_CHECK(csg::Norm(camera.ToCamera(camera.Center())) < 1e-12, "the centre is not the origin");
  const csg::Vec3 axis = camera.PixelDirection(camera.K[2], camera.K[5]);
  CSG_CHECK(csg::Norm(axis - camera.ViewDirection()) < 1e-12, "principal ray is not the axis");
  double u = 0, v = 0;
  CSG_CHECK(!camera.Project(camera.Center() - camera.ViewDirection(), u, v), "behind projected");

  // Look-at: the target lands on the principal point, world up points up the image.
  const csg::Camera look =
    csg::MakeLookAtCamera({ 0, -4, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, 200, 101, 81);
  CSG_CHECK(look.Project({ 0, 0, 1 }, u, v) && u == 50 && v == 40, "look-at target at %g %g", u, v);
  CSG_CHECK(look.Project({ 0, 0, 1.5 }, u, v) && v < 40, "up is down the image (v = %g)", v);
  CSG_CHECK(look.Project({ 0.5, 0, 1 }, u, v) && u > 50, "+x is not right (u = %g)", u);
}

/** K, R, t back from P, at any scale and sign; a singular P is refused. */
void TestFromProjection()
{
  const csg::Camera camera = GeneralCamera();
  for (double scale : { 1.0, -3.5, 1e-4 })
  {
    auto p = camera.ProjectionMatrix();
    for (double& v : p)
    {
      v *= scale;
    }
    csg::Camera back;
    std::string error;
    CSG_CHECK(csg::CameraFromProjectionMatrix(p, back, &error), "%s", error.c_str());
    double worst = 0;
    for (int i = 0; i < 9; ++i)
    {
      worst = std::max(
        { worst, std::abs(back.K[i] - camera.K[i]) / 1000, std::abs(back.R[i] - camera.R[i]) });
    }
    for (int i = 0; i < 3; ++i)
    {
      worst = std::max(worst, std::abs(back.T[i] - camera.T[i]));
    }
    CSG_CHECK(worst < 1e-9, "scale %g: K, R, t differ by %g", scale, worst);
  }
  std::array<double, 12> singular{ 1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 5 };
  csg::Camera back;
  std::string error;
  CSG_CHECK(!csg::CameraFromProjectionMatrix(singular, back, &error) && Contains(error, "singular"),
    "singular P: '%s'", error.c_str());
}

void TestJSON()
{
  std::vector<csg::Camera> cameras{ GeneralCamera(),
    csg::MakeLookAtCamera({ 0.3, 3, 0.1 }, { 0, 0, 0 }, { 0, 0, 1 }, 226.7, 200, 200) };
  cameras[1].Image = "view001.png";
  const std::string path = "TestCamera.cameras.json";
  std::string error;
  CSG_CHECK(csg::WriteCamerasJSONFile(path, cameras, &error), "%s", error.c_str());
  std::vector<csg::Camera> read;
  CSG_CHECK(csg::ReadCameraFile(path, read, &error), "%s", error.c_str());
  CSG_CHECK(read.size() == 2, "%zu cameras read", read.size());
  for (size_t i = 0; i < std::min(read.size(), cameras.size()); ++i)
  {
    CSG_CHECK(read[i].Image == cameras[i].Image && read[i].K == cameras[i].K &&
        read[i].R == cameras[i].R && read[i].T == cameras[i].T &&
        read[i].Width == cameras[i].Width && read[i].Height == cameras[i].Height,
      "camera %zu does not read back exactly", i);
  }
  std::remove(path.c_str());

  const std::string k = "\"K\":[1,0,0,0,1,0,0,0,1]", r = "\"R\":[1,0,0,0,1,0,0,0,1]";
  const struct
  {
    std::string Text, Message;
  } bad[] = {
    { "{}", "expected an array of cameras" },
    { "[{\"image\":\"a.png\"," + r + ",\"t\":[0,0,0]}]", "/0: missing field \"K\"" },
    { "[{\"image\":\"a.png\",\"K\":[1,0,0,0,1,0,0,0]," + r + ",\"t\":[0,0,0]}]",
      "/0/K: expected an array of 9 numbers" },
    { "[{\"image\":\"a.png\"," + k + ",\"R\":[1,0,0,0,2,0,0,0,1],\"t\":[0,0,0]}]",
      "/0: R is not a rotation" },
    { "[{\"image\":\"a.png\"," + k + ",\"R\":[1,0,0,0,1,0,0,0,-1],\"t\":[0,0,0]}]",
      "/0: R is a reflection" },
    { "[{\"image\":\"a.png\"," + k + "," + r + ",\"t\":[0,\"x\",0]}]",
      "/0/t/1: expected a number, got string" },
    { "[{\"K\":[1]}]", "/0/image" },
    { "[{\"image\":\"a.png\"," + k + "," + r + ",\"t\":[0,0,0],\"width\":-3}]", "/0/width" },
    { "[{\"image\":\"a.png\",", "parse error" },
  };
  for (const auto& b : bad)
  {
    std::string message;
    CSG_CHECK(!csg::ReadCamerasJSON(b.Text, read, &message) && Contains(message, b.Message),
      "%s gave \"%s\", expected \"%s\"", b.Text.c_str(), message.c_str(), b.Message.c_str());
  }
}

void TestMiddlebury()
{
  // The first line of Middlebury's dinoSR_par.txt and a second, synthetic view.
  const std::string line1 =
    "dinoSR0001.png 3310.400000 0.000000 316.730000 0.000000 3325.500000 "
    "200.550000 0.000000 0.000000 1.000000 -0.14396457836077139000 "
    "0.96965263281337499000 0.19760617153779569000 -0.90366580603479685000 "
    "-0.04743335255026152200 -0.42560419233334673000 -0.40331536459778505000 "
    "-0.23984130575212276000 0.88306936201487163000 -0.010415508744 "
    "-0.0294278883669 0.673097816109";
  const std::string line2 = "b.png 100 0 50 0 100 40 0 0 1 1 0 0 0 1 0 0 0 1 0.5 -0.25 3";
  const std::string path = "TestCamera_par.txt";
  {
    std::ofstream out(path);
    out << "2\n" << line1 << "\r\n" << line2 << "\n\n";
  }
  std::vector<csg::Camera> cameras;
  std::string error;
  CSG_CHECK(csg::ReadCameraFile(path, cameras, &error), "%s", error.c_str());
  std::remove(path.c_str());
  CSG_CHECK(cameras.size() == 2, "%zu cameras", cameras.size());
  if (cameras.size() == 2)
  {
    CSG_CHECK(cameras[0].Image == "dinoSR0001.png" && cameras[0].K[0] == 3310.4 &&
        cameras[0].R[8] == 0.88306936201487163 && cameras[0].T[2] == 0.673097816109,
      "dino camera fields");
    CSG_CHECK(cameras[1].Image == "b.png" && cameras[1].T[0] == 0.5 && cameras[1].K[5] == 40,
      "second camera fields");
    // The dino's bounding box centre (the dataset README) is seen near the image centre.
    double u = 0, v = 0;
    CSG_CHECK(cameras[0].Project({ -0.0255, 0.02468, -0.02118 }, u, v) && u > 0 && u < 640 &&
        v > 0 && v < 480,
      "dino box centre projects to %g %g", u, v);
  }

  const struct
  {
    std::string Text, Message;
  } bad[] = {
    { "", "empty file" },
    { "two\n" + line2, "line 1: expected the number of views" },
    { "3\n" + line2 + "\n" + line2, "line 1 announces 3 views, the file has 2" },
    { "1\n" + line2 + "\n" + line2, "line 3: more views than the 1" },
    { "1\nb.png 100 0 50 0 100 40 0 0 1 1 0 0 0 1 0 0 0 1 0.5 -0.25",
      "line 2: expected an image name and 21 numbers (K, R row-major, t), got 20" },
    { "1\nb.png 100 0 50 0 100 40 0 0 1 1 0 0 0 1 0 0 0 1 0.5 -0.25 3 4", "more than 21" },
    { "1\nb.png 100 0 50 0 100 40 0 0 1 1 0 0 0 1 0 0 0 1 0.5 -0.25 3x", "\"3x\" is not a finite" },
    { "1\nb.png 100 0 50 0 100 40 0 0 1 1 0 0 0 1 0 0 1 0 0.5 -0.25 3",
      "line 2: R is not a rotation" },
    { "1\nb.png 100 0 50 5 100 40 0 0 1 1 0 0 0 1 0 0 0 1 0.5 -0.25 3", "line 2: K must be upper" },
    // Found by the Cameras fuzz target: a Latin-1 name, which the JSON writer then threw on.
    { "1\nb\xCF.png 100 0 50 0 100 40 0 0 1 1 0 0 0 1 0 0 0 1 0.5 -0.25 3",
      "line 2: the image name is not UTF-8" },
  };
  for (const auto& b : bad)
  {
    std::string message;
    CSG_CHECK(
      !csg::ReadMiddleburyCameras(b.Text, cameras, &message) && Contains(message, b.Message),
      "gave \"%s\", expected \"%s\"", message.c_str(), b.Message.c_str());
  }
  std::string message;
  CSG_CHECK(!csg::ReadCameraFile("no/such/file_par.txt", cameras, &message) &&
      Contains(message, "no/such/file_par.txt: cannot open"),
    "missing file: \"%s\"", message.c_str());
}
}

int main()
{
  TestRoundTrip();
  TestFromProjection();
  TestJSON();
  TestMiddlebury();
  return csgtest::Finish("TestCamera");
}
