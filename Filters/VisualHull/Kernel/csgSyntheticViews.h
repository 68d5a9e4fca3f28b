// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgSyntheticViews_h
#define csgSyntheticViews_h

#include "csgCamera.h"
#include "csgMesh.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace csg
{
/**
 * `count` cameras on the sphere of radius `distance` around `center`, each looking at it
 * (MakeLookAtCamera). Directions follow the Halton sequence (bases 2 and 3) mapped to the
 * sphere by equal area, so every prefix is spread evenly and the first N cameras of any
 * longer set are the same: visual hulls from growing counts are nested.
 */
std::vector<Camera> MakeSphereCameras(
  int count, const Vec3& center, double distance, double focalPixels, int width, int height);

/**
 * A knotted rope, the object of the paper's visual hull case: a tube of radius `tubeRadius`
 * around the (p, q) torus knot ((R + r cos q s) cos p s, (R + r cos q s) sin p s, r sin q s),
 * s in [0, 2 pi), with R = `majorRadius`, r = `minorRadius`; (2, 3) is the trefoil. The tube's
 * frame is the torus normal at the knot, which is orthogonal to the knot's tangent and
 * periodic, so the tube closes without twist. Triangles, outward; `segments` along the knot,
 * `sides` around it. Self-intersecting when the tube is thicker than the strands are apart.
 */
Mesh MakeTorusKnot(
  int p, int q, double majorRadius, double minorRadius, double tubeRadius, int segments, int sides);

/**
 * The silhouette of a closed mesh as a binary mask (CV_8U, 255 = object, camera.Width x
 * camera.Height): a pixel is set when its centre lies inside the projection of a facet (any
 * simple polygon; scanline fill, edges half-open in v so that shared edges are decided once).
 * False when the camera has no image size or a mesh point is not in front of it.
 */
bool RasterizeMask(const Mesh& mesh, const Camera& camera, cv::Mat& mask, std::string* error);

/**
 * The project's synthetic dataset: into the existing `folder`, one mask per camera
 * (view000.png, ...; cameras[i].Image is set to its name) and `cameras.json`
 * (WriteCamerasJSON), ready for ReadCameraFile and ReadSilhouette.
 */
bool WriteSyntheticViews(
  const Mesh& mesh, std::vector<Camera>& cameras, const std::string& folder, std::string* error);
}

#endif
