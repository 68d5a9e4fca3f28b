// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgSilhouette_h
#define csgSilhouette_h

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace csg
{
/** A closed polygon in pixel coordinates (u right, v down), the last point joining the first. */
using PixelLoop = std::vector<std::array<double, 2>>;

/**
 * One connected foreground region: its outer boundary and its holes.
 *
 * Orientation, in the pixel frame (u right, v down): outer loops have a positive signed area
 * 0.5 sum(u_i v_{i+1} - u_{i+1} v_i), holes a negative one. On a displayed image (v down) that
 * is outer loops clockwise, holes counter-clockwise; seen along the camera's viewing direction
 * (+z, with x right and y down) it is counter-clockwise around +z, so the region is on the
 * left of each edge under the positive winding rule.
 */
struct SilhouetteRegion
{
  PixelLoop Outer;
  std::vector<PixelLoop> Holes;
};

/** All regions of one image. Regions nested in holes of others are regions of their own. */
struct Silhouette
{
  int Width = 0, Height = 0;
  std::vector<SilhouetteRegion> Regions;
};

struct SilhouetteOptions
{
  double Threshold = 127; // foreground: grey (or background difference) above this, 8-bit scale
  bool Invert = false;    // foreground below the threshold (dark object, light background)
  int OpenSize = 0;       // diameter in pixels of the opening (removes specks); < 2: none
  int CloseSize = 0;      // diameter in pixels of the closing (fills cracks); < 2: none
  double Tolerance = 1.0; // approxPolyDP distance in pixels; 0 keeps every contour corner
  double MinimumArea = 4; // regions and holes smaller than this many square pixels are dropped
};

/**
 * Binary mask (CV_8U, 255 = object) of an 8-bit grey or colour image: threshold of the grey
 * value, or, with a non-empty `background` of the same size and type, of the largest per
 * channel absolute difference; then opening and closing with elliptical kernels.
 */
cv::Mat SilhouetteMask(
  const cv::Mat& image, const cv::Mat& background, const SilhouetteOptions& options);

/**
 * Polygons of a binary mask (non-zero = object): findContours with the two-level RETR_CCOMP
 * hierarchy (outer boundaries and their holes), simplified by approxPolyDP, oriented as above.
 * The contours follow the outline of the object pixels' squares (pixel (i, j) covers
 * [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5]), midway between object and background pixel
 * centres, so a mask sampled at pixel centres gives polygons within about half a pixel (plus
 * Tolerance) of the true outline, on either side. The 8-connected trace cuts concave corners
 * by a quarter pixel (so squares meeting at a corner keep a neck rather than a pinch), and a
 * raw region's area is its pixel count plus 1/8 per concave corner. Where simplified loops
 * touch or cross (the cone would not be a 2-manifold), smaller tolerances are tried down to
 * the raw contour; false with a message should even that touch itself.
 */
bool ExtractSilhouette(const cv::Mat& mask, const SilhouetteOptions& options,
  Silhouette& silhouette, std::string* error);

/** Reads `imagePath` (and `backgroundPath` unless empty), then SilhouetteMask and
 * ExtractSilhouette; errors name the file. */
bool ReadSilhouette(const std::string& imagePath, const std::string& backgroundPath,
  const SilhouetteOptions& options, Silhouette& silhouette, std::string* error);

/** Signed area, positive for loops counter-clockwise in the (u, v) frame. */
double SignedArea(const PixelLoop& loop);

/** Whether (u, v) lies inside the silhouette (even-odd over all loops). */
bool SilhouetteContains(const Silhouette& silhouette, double u, double v);
}

#endif
