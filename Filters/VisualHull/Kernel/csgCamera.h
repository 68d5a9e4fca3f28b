// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgCamera_h
#define csgCamera_h

#include "csgGeometry.h"

#include <array>
#include <string>
#include <vector>

namespace csg
{
/**
 * A calibrated pinhole camera, P = K [R | t] (the Middlebury and OpenCV convention).
 *
 * Camera frame: x right, y down, z forward (depth), x_cam = R X + t for a world point X.
 * Pixel coordinates (u, v): u right, v down, origin top-left, and pixel (i, j) has its centre
 * at (u, v) = (i, j) (as OpenCV's findContours reports boundary pixels).
 */
struct Camera
{
  std::string Image; // image file, relative to the camera file
  std::array<double, 9> K{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } }; // row-major intrinsics, k33 = 1
  std::array<double, 9> R{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } }; // row-major rotation, world to camera
  std::array<double, 3> T{ { 0, 0, 0 } };
  int Width = 0, Height = 0; // pixels; 0 where the file does not say (Middlebury)

  /** Row-major 3x4 K [R | t]. */
  std::array<double, 12> ProjectionMatrix() const;
  /** Optical centre -R^T t. */
  Vec3 Center() const;
  /** World direction of the optical axis (third row of R). */
  Vec3 ViewDirection() const;
  /** R X + t: the z component is the depth. */
  Vec3 ToCamera(const Vec3& world) const;
  /** Pixel of a world point; false (u, v untouched) when it is not in front of the camera. */
  bool Project(const Vec3& world, double& u, double& v) const;
  /** World direction of the ray through pixel (u, v), scaled so that its depth component is
   * 1: the ray is Center() + depth * PixelDirection(u, v). */
  Vec3 PixelDirection(double u, double v) const;
  /** The point at `depth` on the ray through pixel (u, v). */
  Vec3 BackProject(double u, double v, double depth) const;
};

/** Camera at `eye` looking at `target`, image y axis along -up, square pixels, principal point
 * at the image centre ((width - 1) / 2, (height - 1) / 2). */
Camera MakeLookAtCamera(
  const Vec3& eye, const Vec3& target, const Vec3& up, double focalPixels, int width, int height);

/** The camera of a 3x4 projection matrix (row-major, any non-zero scale): the RQ
 * decomposition of its left 3x3 block into K (positive focal lengths, k33 = 1) and R
 * (determinant +1), then t = K^-1 p4. False with a message when the block is singular. Width,
 * Height and Image are left as they are. */
bool CameraFromProjectionMatrix(
  const std::array<double, 12>& projection, Camera& camera, std::string* error);

/** False with a message when K is not upper triangular with k33 = 1 and non-zero focal
 * lengths, or R is not a rotation (orthonormal, determinant +1, to 1e-4: real calibrations such as
 * Middlebury's are orthonormal to about 1e-6 only), or t not finite. */
bool ValidateCamera(const Camera& camera, std::string* error);

/**
 * Camera file, JSON: an array with one object per view,
 *
 *   [{"image": "view000.png", "K": [9 numbers], "R": [9 numbers], "t": [3 numbers],
 *     "width": 200, "height": 200}, ...]
 *
 * K and R row-major, P = K [R | t]; "width" and "height" optional (0 = unknown). On failure
 * *error is "<JSON pointer>: <what>", e.g. "/2/R: not a rotation (R R^T != I)".
 */
bool ReadCamerasJSON(const std::string& text, std::vector<Camera>& cameras, std::string* error);
std::string WriteCamerasJSON(const std::vector<Camera>& cameras);

/**
 * Middlebury multi-view `_par.txt`: line 1 the number of views, then one line per view,
 * "imgname.png k11 k12 k13 k21 k22 k23 k31 k32 k33 r11 r12 r13 r21 r22 r23 r31 r32 r33 t1 t2 t3".
 * On failure *error is "line <n>: <what>".
 */
bool ReadMiddleburyCameras(
  const std::string& text, std::vector<Camera>& cameras, std::string* error);

/** Reads a camera file, JSON when its name ends in ".json", Middlebury otherwise; errors are
 * prefixed with the path. */
bool ReadCameraFile(const std::string& path, std::vector<Camera>& cameras, std::string* error);
bool WriteCamerasJSONFile(
  const std::string& path, const std::vector<Camera>& cameras, std::string* error);
}

#endif
