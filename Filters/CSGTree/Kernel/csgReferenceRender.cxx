// SPDX-License-Identifier: BSD-3-Clause
#include "csgReferenceRender.h"

#include "csgProgress.h"
#include "csgTraversal.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

namespace csg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/** A pinhole camera ready to make the ray of a pixel. */
struct PixelCamera
{
  Vec3 Position, Forward, Right, Up; // Right and Up scaled to the image plane at distance 1
  int Width = 1, Height = 1;

  Ray RayThrough(int i, int j) const
  {
    const double u = 2.0 * (i + 0.5) / this->Width - 1.0;
    const double v = 2.0 * (j + 0.5) / this->Height - 1.0;
    // Unit direction, so that the traversal's t is the distance from the camera.
    return { this->Position, Normalized(this->Forward + u * this->Right + v * this->Up) };
  }
};

/** Headlight shading: ambient + Lambert diffuse in the primitive colour, white highlight. */
void Shade(const Primitive& primitive, const Vec3& normal, const Vec3& direction, uint8_t rgb[3])
{
  const double c = std::fabs(Dot(normal, direction));
  const double diffuse = 0.2 + 0.7 * c;
  const double specular = 0.3 * std::pow(c, 40.0); // half vector = view direction
  for (int k = 0; k < 3; ++k)
  {
    const double value = primitive.Color[k] * diffuse + specular;
    rgb[k] = static_cast<uint8_t>(std::lround(255.0 * std::min(1.0, std::max(0.0, value))));
  }
}

uint8_t Channel(double value)
{
  return static_cast<uint8_t>(std::lround(255.0 * std::min(1.0, std::max(0.0, value))));
}
}

ReferenceImage RenderReference(const Scene& scene, const ReferenceRenderOptions& options)
{
  ReferenceImage image;
  if (options.Width < 1 || options.Height < 1)
  {
    image.ErrorMessage = "the image needs a width and a height of 1 or more";
    return image;
  }
  // The camera: vtkRenderer::ResetCamera, then vtkCamera's view frame.
  RenderCamera camera = options.Camera;
  if (!(Norm(camera.Position - camera.FocalPoint) > 0))
  {
    image.ErrorMessage = "Position and FocalPoint coincide.";
    return image;
  }
  const Vec3 viewPlaneNormal = Normalized(camera.Position - camera.FocalPoint);
  if (std::fabs(Dot(Normalized(camera.ViewUp), viewPlaneNormal)) > 0.999)
  {
    image.Warning = "Resetting view-up since view plane normal is parallel";
    camera.ViewUp = Vec3(-camera.ViewUp.z, camera.ViewUp.x, camera.ViewUp.y);
  }
  const double aspect = static_cast<double>(options.Width) / options.Height;
  const double angle = camera.ViewAngle * Pi / 180.0;
  Box box;
  if (camera.ResetCamera && FramingBounds(scene, box))
  {
    const double diagonal = Norm(box.hi - box.lo);
    const double radius = diagonal > 0 ? 0.5 * diagonal : 0.5;
    // A portrait image is limited by its horizontal angle.
    const double framed = aspect >= 1.0 ? angle : 2.0 * std::atan(std::tan(0.5 * angle) * aspect);
    camera.FocalPoint = box.Center();
    camera.Position = camera.FocalPoint + (radius / std::sin(0.5 * framed)) * viewPlaneNormal;
  }
  PixelCamera pixels;
  pixels.Width = options.Width;
  pixels.Height = options.Height;
  pixels.Position = camera.Position;
  pixels.Forward = -1.0 * viewPlaneNormal;
  const Vec3 sideways = Normalized(Cross(camera.ViewUp, viewPlaneNormal));
  camera.ViewUp = Cross(viewPlaneNormal, sideways);
  const double tanHalf = std::tan(0.5 * angle);
  pixels.Right = (tanHalf * aspect) * sideways;
  pixels.Up = tanHalf * camera.ViewUp;

  const size_t count = static_cast<size_t>(options.Width) * static_cast<size_t>(options.Height);
  image.Width = options.Width;
  image.Height = options.Height;
  image.PrimitiveId.resize(count);
  image.FaceId.resize(count);
  image.Depth.resize(count);
  image.Normal.resize(3 * count);
  image.RGB.resize(3 * count);
  image.Steps.resize(count);
  const uint8_t background[3] = { Channel(options.Background[0]), Channel(options.Background[1]),
    Channel(options.Background[2]) };

  tbb::enumerable_thread_specific<TraversalStacks> stacks;
  std::atomic<bool> abort{ false };
  std::atomic<size_t> done{ 0 };
  const auto start = std::chrono::steady_clock::now();
  const bool finished = RunWithProgress(
    WorkerThreads(options.NumberOfThreads), options.Progress, abort,
    [&] { return std::min(0.99, static_cast<double>(done.load()) / count); },
    [&] {
      tbb::parallel_for(
        tbb::blocked_range<size_t>(0, count, 1024), [&](const tbb::blocked_range<size_t>& range) {
          if (abort)
          {
            return;
          }
          TraversalStacks& local = stacks.local();
          for (size_t p = range.begin(); p != range.end(); ++p)
          {
            const Ray ray = pixels.RayThrough(
              static_cast<int>(p % options.Width), static_cast<int>(p / options.Width));
            const TraversalResult result = Traverse(scene, ray, 0.0, local);
            const Hit& hit = result.Nearest;
            image.Steps[p] = result.Steps;
            if (hit.Primitive >= 0 && std::isfinite(hit.T))
            {
              image.PrimitiveId[p] = hit.Primitive;
              image.FaceId[p] = hit.Face;
              image.Depth[p] = static_cast<float>(hit.T);
              for (int k = 0; k < 3; ++k)
              {
                image.Normal[3 * p + k] = static_cast<float>(hit.Normal[k]);
              }
              Shade(scene.Primitives[hit.Primitive], hit.Normal, ray.Direction, &image.RGB[3 * p]);
            }
            else
            {
              image.PrimitiveId[p] = -1;
              image.FaceId[p] = -1;
              image.Depth[p] = std::numeric_limits<float>::infinity();
              std::fill(image.Normal.begin() + 3 * p, image.Normal.begin() + 3 * p + 3, 0.0f);
              std::copy(background, background + 3, image.RGB.begin() + 3 * p);
            }
          }
          done += range.size();
        });
    });
  image.Milliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!finished)
  {
    ReferenceImage aborted;
    aborted.ErrorMessage = "aborted";
    return aborted;
  }
  double totalSteps = 0;
  for (int32_t s : image.Steps)
  {
    totalSteps += s;
  }
  image.MeanStepsPerPixel = totalSteps / static_cast<double>(count);
  image.Camera = camera;
  image.Ok = true;
  return image;
}
}
