// SPDX-License-Identifier: BSD-3-Clause
#include "csgCamera.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace csg
{
std::array<double, 12> Camera::ProjectionMatrix() const
{
  std::array<double, 12> p{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        p[4 * i + j] += this->K[3 * i + k] * (j < 3 ? this->R[3 * k + j] : this->T[k]);
      }
    }
  }
  return p;
}

Vec3 Camera::Center() const
{
  const auto& r = this->R;
  const auto& t = this->T;
  return { -(r[0] * t[0] + r[3] * t[1] + r[6] * t[2]), -(r[1] * t[0] + r[4] * t[1] + r[7] * t[2]),
    -(r[2] * t[0] + r[5] * t[1] + r[8] * t[2]) };
}

Vec3 Camera::ViewDirection() const
{
  return { this->R[6], this->R[7], this->R[8] };
}

Vec3 Camera::ToCamera(const Vec3& x) const
{
  const auto& r = this->R;
  return { r[0] * x.x + r[1] * x.y + r[2] * x.z + this->T[0],
    r[3] * x.x + r[4] * x.y + r[5] * x.z + this->T[1],
    r[6] * x.x + r[7] * x.y + r[8] * x.z + this->T[2] };
}

bool Camera::Project(const Vec3& world, double& u, double& v) const
{
  const Vec3 c = this->ToCamera(world);
  if (!(c.z > 0))
  {
    return false;
  }
  const auto& k = this->K;
  u = (k[0] * c.x + k[1] * c.y) / c.z + k[2];
  v = k[4] * c.y / c.z + k[5];
  return true;
}

Vec3 Camera::PixelDirection(double u, double v) const
{
  // K^-1 (u, v, 1) for upper-triangular K with k33 = 1, then R^T.
  const auto& k = this->K;
  const double y = (v - k[5]) / k[4];
  const double x = (u - k[2] - k[1] * y) / k[0];
  const auto& r = this->R;
  return { r[0] * x + r[3] * y + r[6], r[1] * x + r[4] * y + r[7], r[2] * x + r[5] * y + r[8] };
}

Vec3 Camera::BackProject(double u, double v, double depth) const
{
  return this->Center() + depth * this->PixelDirection(u, v);
}

Camera MakeLookAtCamera(
  const Vec3& eye, const Vec3& target, const Vec3& up, double focalPixels, int width, int height)
{
  const Vec3 z = Normalized(target - eye);
  const Vec3 x = Normalized(Cross(z, up)); // right: forward x up
  const Vec3 y = Cross(z, x);              // down, so that (x, y, z) is right-handed
  Camera camera;
  camera.Width = width;
  camera.Height = height;
  camera.K = { focalPixels, 0, 0.5 * (width - 1), 0, focalPixels, 0.5 * (height - 1), 0, 0, 1 };
  camera.R = { x.x, x.y, x.z, y.x, y.y, y.z, z.x, z.y, z.z };
  camera.T = { -Dot(x, eye), -Dot(y, eye), -Dot(z, eye) };
  return camera;
}

bool CameraFromProjectionMatrix(
  const std::array<double, 12>& projection, Camera& camera, std::string* error)
{
  // P is defined up to scale: choose its sign so that det(M) > 0, then R has determinant +1.
  Vec3 m[3], p4;
  for (int i = 0; i < 3; ++i)
  {
    m[i] = Vec3(projection[4 * i], projection[4 * i + 1], projection[4 * i + 2]);
    p4[i] = projection[4 * i + 3];
  }
  const double det = Dot(m[0], Cross(m[1], m[2]));
  if (!(std::abs(det) > 1e-12 * Norm(m[0]) * Norm(m[1]) * Norm(m[2])))
  {
    if (error)
    {
      *error = "the projection matrix's left 3x3 block is singular";
    }
    return false;
  }
  const double sign = det > 0 ? 1 : -1;
  for (int i = 0; i < 3; ++i)
  {
    m[i] = sign * m[i];
    p4[i] *= sign;
  }
  // RQ by Gram-Schmidt from the last row up: M = K R, K upper triangular.
  double k[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  Vec3 r[3];
  k[8] = Norm(m[2]);
  r[2] = (1 / k[8]) * m[2];
  k[5] = Dot(m[1], r[2]);
  const Vec3 y = m[1] - k[5] * r[2];
  k[4] = Norm(y);
  r[1] = (1 / k[4]) * y;
  k[2] = Dot(m[0], r[2]);
  k[1] = Dot(m[0], r[1]);
  const Vec3 x = m[0] - k[1] * r[1] - k[2] * r[2];
  k[0] = Norm(x);
  r[0] = (1 / k[0]) * x;
  // t = K^-1 p4 by back substitution, before K is scaled to k33 = 1.
  const double t2 = p4[2] / k[8];
  const double t1 = (p4[1] - k[5] * t2) / k[4];
  const double t0 = (p4[0] - k[1] * t1 - k[2] * t2) / k[0];
  const double scale = k[8];
  for (int i = 0; i < 9; ++i)
  {
    camera.K[i] = k[i] / scale;
  }
  for (int i = 0; i < 3; ++i)
  {
    camera.R[3 * i] = r[i].x;
    camera.R[3 * i + 1] = r[i].y;
    camera.R[3 * i + 2] = r[i].z;
  }
  camera.T = { t0, t1, t2 };
  return true;
}

bool ValidateCamera(const Camera& camera, std::string* error)
{
  const auto fail = [error](const char* message) {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  for (double v : camera.K)
  {
    if (!std::isfinite(v))
    {
      return fail("K has a non-finite entry");
    }
  }
  const auto& k = camera.K;
  if (k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
  {
    return fail("K must be upper triangular with k33 = 1");
  }
  if (k[0] == 0 || k[4] == 0)
  {
    return fail("K has a zero focal length");
  }
  const auto& r = camera.R;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const double dot =
        r[3 * i] * r[3 * j] + r[3 * i + 1] * r[3 * j + 1] + r[3 * i + 2] * r[3 * j + 2];
      if (!(std::abs(dot - (i == j ? 1.0 : 0.0)) <= 1e-4))
      {
        return fail("R is not a rotation (R R^T != I)");
      }
    }
  }
  const double det = Dot(Vec3(&r[0]), Cross(Vec3(&r[3]), Vec3(&r[6])));
  if (!(det > 0))
  {
    return fail("R is a reflection (determinant -1)");
  }
  for (double v : camera.T)
  {
    if (!std::isfinite(v))
    {
      return fail("t has a non-finite entry");
    }
  }
  if (camera.Width < 0 || camera.Height < 0)
  {
    return fail("negative image size");
  }
  return true;
}

namespace
{
using nlohmann::json;

/** A malformed file: where and what. Never leaves this file. */
struct FileError
{
  std::string Where, Message;
};

template <size_t N>
std::array<double, N> NumberArray(const json& object, const char* key, const std::string& path)
{
  const auto it = object.find(key);
  if (it == object.end())
  {
    throw FileError{ path, std::string("missing field \"") + key + "\"" };
  }
  const std::string at = path + "/" + key;
  if (!it->is_array() || it->size() != N)
  {
    throw FileError{ at, "expected an array of " + std::to_string(N) + " numbers" };
  }
  std::array<double, N> values{};
  for (size_t i = 0; i < N; ++i)
  {
    if (!(*it)[i].is_number())
    {
      throw FileError{ at + "/" + std::to_string(i),
        std::string("expected a number, got ") + (*it)[i].type_name() };
    }
    values[i] = (*it)[i].get<double>();
  }
  return values;
}

int Size(const json& object, const char* key, const std::string& path)
{
  const auto it = object.find(key);
  if (it == object.end())
  {
    return 0;
  }
  if (!it->is_number_integer() || it->get<int64_t>() <= 0 || it->get<int64_t>() > (1 << 20))
  {
    throw FileError{ path + "/" + key, "expected a positive integer" };
  }
  return it->get<int>();
}

void Validate(const Camera& camera, const std::string& where)
{
  std::string problem;
  if (!ValidateCamera(camera, &problem))
  {
    throw FileError{ where, problem };
  }
}

// Image names are text: JSON, which the cameras are written to, holds UTF-8 only (nlohmann
// checks it when it writes).
bool IsUtf8(const std::string& text)
{
  try
  {
    static_cast<void>(json(text).dump());
    return true;
  }
  catch (const json::type_error&)
  {
    return false;
  }
}

bool Report(const FileError& e, std::string* error)
{
  if (error)
  {
    *error = e.Where.empty() ? e.Message : e.Where + ": " + e.Message;
  }
  return false;
}

bool ReadText(const std::string& path, std::string& text, std::string* error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return Report({ path, "cannot open" }, error);
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}

bool ReadCamerasJSON(const std::string& text, std::vector<Camera>& cameras, std::string* error)
{
  try
  {
    const json doc = json::parse(text);
    if (!doc.is_array())
    {
      throw FileError{ "", std::string("expected an array of cameras, got ") + doc.type_name() };
    }
    std::vector<Camera> read;
    for (size_t i = 0; i < doc.size(); ++i)
    {
      const json& v = doc[i];
      const std::string path = "/" + std::to_string(i);
      if (!v.is_object())
      {
        throw FileError{ path, std::string("expected an object, got ") + v.type_name() };
      }
      Camera camera;
      const auto image = v.find("image");
      if (image == v.end() || !image->is_string())
      {
        throw FileError{ path + "/image", "expected the image file name (a string)" };
      }
      camera.Image = image->get<std::string>();
      camera.K = NumberArray<9>(v, "K", path);
      camera.R = NumberArray<9>(v, "R", path);
      camera.T = NumberArray<3>(v, "t", path);
      camera.Width = Size(v, "width", path);
      camera.Height = Size(v, "height", path);
      Validate(camera, path);
      read.push_back(std::move(camera));
    }
    cameras = std::move(read);
    return true;
  }
  catch (const json::exception& e)
  {
    return Report({ "", e.what() }, error);
  }
  catch (const FileError& e)
  {
    return Report(e, error);
  }
}

std::string WriteCamerasJSON(const std::vector<Camera>& cameras)
{
  // One camera per line; nlohmann writes the shortest text that reads back exactly.
  std::string text = "[";
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    const Camera& c = cameras[i];
    json v = { { "image", c.Image }, { "K", c.K }, { "R", c.R }, { "t", c.T } };
    if (c.Width > 0 && c.Height > 0)
    {
      v["width"] = c.Width;
      v["height"] = c.Height;
    }
    text += (i ? ",\n " : "\n ") + v.dump();
  }
  return text + "\n]\n";
}

bool ReadMiddleburyCameras(
  const std::string& text, std::vector<Camera>& cameras, std::string* error)
{
  try
  {
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    const auto nextLine = [&]() {
      // Blank lines (a trailing newline, Windows line ends) carry nothing.
      while (std::getline(in, line))
      {
        ++lineNumber;
        if (line.find_first_not_of(" \t\r") != std::string::npos)
        {
          return true;
        }
      }
      return false;
    };
    const auto where = [&]() { return "line " + std::to_string(lineNumber); };
    if (!nextLine())
    {
      throw FileError{ "", "empty file (expected the number of views on line 1)" };
    }
    char* end = nullptr;
    const long count = std::strtol(line.c_str(), &end, 10);
    if (end == line.c_str() || std::string(end).find_first_not_of(" \t\r") != std::string::npos ||
      count < 0)
    {
      throw FileError{ where(), "expected the number of views, got \"" + line + "\"" };
    }
    std::vector<Camera> read;
    for (long i = 0; i < count; ++i)
    {
      if (!nextLine())
      {
        throw FileError{ "",
          "line 1 announces " + std::to_string(count) + " views, the file has " +
            std::to_string(i) };
      }
      std::istringstream fields(line);
      Camera camera;
      fields >> camera.Image;
      if (!IsUtf8(camera.Image))
      {
        throw FileError{ where(), "the image name is not UTF-8 text" };
      }
      double values[21];
      int n = 0;
      for (std::string token; fields >> token; ++n)
      {
        if (n == 21)
        {
          throw FileError{ where(), "more than 21 numbers after the image name" };
        }
        values[n] = std::strtod(token.c_str(), &end);
        if (*end != '\0' || !std::isfinite(values[n]))
        {
          throw FileError{ where(), "\"" + token + "\" is not a finite number" };
        }
      }
      if (n != 21)
      {
        throw FileError{ where(),
          "expected an image name and 21 numbers (K, R row-major, t), got " + std::to_string(n) +
            " numbers" };
      }
      std::copy(values, values + 9, camera.K.begin());
      std::copy(values + 9, values + 18, camera.R.begin());
      std::copy(values + 18, values + 21, camera.T.begin());
      Validate(camera, where());
      read.push_back(std::move(camera));
    }
    if (nextLine())
    {
      throw FileError{ where(),
        "more views than the " + std::to_string(count) + " line 1 announces" };
    }
    cameras = std::move(read);
    return true;
  }
  catch (const FileError& e)
  {
    return Report(e, error);
  }
}

bool ReadCameraFile(const std::string& path, std::vector<Camera>& cameras, std::string* error)
{
  std::string text;
  if (!ReadText(path, text, error))
  {
    return false;
  }
  std::string problem;
  const bool ok = EndsWith(path, ".json") ? ReadCamerasJSON(text, cameras, &problem)
                                          : ReadMiddleburyCameras(text, cameras, &problem);
  return ok || Report({ path, problem }, error);
}

bool WriteCamerasJSONFile(
  const std::string& path, const std::vector<Camera>& cameras, std::string* error)
{
  std::ofstream out(path, std::ios::binary);
  out << WriteCamerasJSON(cameras);
  return static_cast<bool>(out) || Report({ path, "cannot write" }, error);
}
}
