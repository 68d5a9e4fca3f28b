// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSilhouetteConeSource
 * @brief   the closed polyhedral viewing cone of one calibrated silhouette
 *
 * The points between two depths that a pinhole camera sees inside an object's
 * silhouette (Baumgart 1974; QuickCSG §9.1): one planar quad per silhouette
 * edge, through the optical centre, and near and far caps. Holes of the
 * silhouette become tunnels, separate regions separate components. The
 * output is a closed 2-manifold oriented outward, ready for
 * vtkNaryBooleanPolyDataFilter or vtkVisualHull.
 *
 * The silhouette is, in this order of precedence, the vtkImageData on the
 * optional input port (unsigned char, 1 to 4 components), the image FileName,
 * or the image a camera file names for CameraIndex (relative to that file).
 * Foreground is grey (or difference to BackgroundFileName) above Threshold,
 * then opening and closing of OpenSize and CloseSize pixels, OpenCV's
 * findContours with holes and approxPolyDP to Tolerance pixels.
 *
 * The camera, P = K [R | t] with x right, y down, z forward and pixel
 * (0, 0) at the centre of the top-left pixel (OpenCV and Middlebury), is
 * entry CameraIndex of CameraFileName (JSON or Middlebury `_par.txt`, see
 * csgCamera.h) when that is set, otherwise the Intrinsics, Rotation and
 * Translation given, directly or through SetProjectionMatrix.
 *
 * The cone spans [NearDepth, FarDepth] along the optical axis, or, with
 * UseBoundingBox, the depths of the Bounds' corners. Errors (unreadable files,
 * bad cameras, an empty silhouette) are reported with vtkErrorMacro and leave
 * the output empty. Field data: `Regions`, `Holes` (of the silhouette) and
 * `ConeFacets`.
 *
 * @sa vtkVisualHull vtkNaryBooleanPolyDataFilter
 */

#ifndef vtkSilhouetteConeSource_h
#define vtkSilhouetteConeSource_h

#include "vtkCSGFiltersVisualHullModule.h" // for export macro
#include "vtkSilhouetteAlgorithm.h"

#include <string> // for std::string

class VTKCSGFILTERSVISUALHULL_EXPORT vtkSilhouetteConeSource : public vtkSilhouetteAlgorithm
{
public:
  static vtkSilhouetteConeSource* New();
  vtkTypeMacro(vtkSilhouetteConeSource, vtkSilhouetteAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The silhouette image file (PNG, JPEG, ... as OpenCV reads them); unused when an image
   * is connected. */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /** An image of the empty scene (default none): foreground is then the largest channel
   * difference to it above Threshold. File images only. */
  vtkSetStdStringFromCharMacro(BackgroundFileName);
  vtkGetCharFromStdStringMacro(BackgroundFileName);
  ///@}

  ///@{
  /** The view of CameraFileName to use (default 0). */
  vtkSetClampMacro(CameraIndex, int, 0, VTK_INT_MAX);
  vtkGetMacro(CameraIndex, int);
  ///@}

  ///@{
  /** Row-major K (default identity), world-to-camera R (default identity) and t (default
   * 0), used without a camera file. */
  vtkSetVectorMacro(Intrinsics, double, 9);
  vtkGetVectorMacro(Intrinsics, double, 9);
  vtkSetVectorMacro(Rotation, double, 9);
  vtkGetVectorMacro(Rotation, double, 9);
  vtkSetVector3Macro(Translation, double);
  vtkGetVector3Macro(Translation, double);
  ///@}

  /** Sets Intrinsics, Rotation and Translation from a row-major 3x4 projection matrix, of
   * any non-zero scale; false (and an error) when its left 3x3 block is singular. */
  bool SetProjectionMatrix(const double projection[12]);

protected:
  vtkSilhouetteConeSource();
  ~vtkSilhouetteConeSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string FileName;
  std::string BackgroundFileName;
  int CameraIndex;
  double Intrinsics[9];
  double Rotation[9];
  double Translation[3];

private:
  vtkSilhouetteConeSource(const vtkSilhouetteConeSource&) = delete;
  void operator=(const vtkSilhouetteConeSource&) = delete;
};

#endif
