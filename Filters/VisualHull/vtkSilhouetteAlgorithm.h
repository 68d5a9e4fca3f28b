// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSilhouetteAlgorithm
 * @brief   the silhouette and depth settings shared by vtkSilhouetteConeSource and vtkVisualHull
 *
 * Both turn calibrated silhouettes into viewing cones (QuickCSG §9.1), so both
 * take the same settings: the camera file, how a silhouette is extracted from
 * an image (foreground above Threshold, or below it with Invert, then an
 * opening of OpenSize and a closing of CloseSize pixels, contours simplified
 * to Tolerance pixels, regions and holes smaller than MinimumArea dropped)
 * and the depth range of each cone (NearDepth to FarDepth, or the depths of
 * the Bounds' corners with UseBoundingBox).
 *
 * @sa vtkSilhouetteConeSource vtkVisualHull
 */

#ifndef vtkSilhouetteAlgorithm_h
#define vtkSilhouetteAlgorithm_h

#include "vtkCSGFiltersVisualHullModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class VTKCSGFILTERSVISUALHULL_EXPORT vtkSilhouetteAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkSilhouetteAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The camera file, JSON or Middlebury `_par.txt` (default none; see csgCamera.h). */
  vtkSetStdStringFromCharMacro(CameraFileName);
  vtkGetCharFromStdStringMacro(CameraFileName);
  ///@}

  ///@{
  /** Foreground threshold on the 8-bit scale (default 127) and whether foreground is dark
   * instead (default off). */
  vtkSetClampMacro(Threshold, double, 0, 255);
  vtkGetMacro(Threshold, double);
  vtkSetMacro(Invert, bool);
  vtkGetMacro(Invert, bool);
  vtkBooleanMacro(Invert, bool);
  ///@}

  ///@{
  /** Diameters in pixels of the morphological opening and closing (default 0: none). */
  vtkSetClampMacro(OpenSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(OpenSize, int);
  vtkSetClampMacro(CloseSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(CloseSize, int);
  ///@}

  ///@{
  /** approxPolyDP distance in pixels (default 1; 0 keeps every contour corner), and the
   * smallest region or hole kept, in square pixels (default 4). */
  vtkSetClampMacro(Tolerance, double, 0, VTK_DOUBLE_MAX);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(MinimumArea, double, 0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumArea, double);
  ///@}

  ///@{
  /** Depth range of a cone along the optical axis (defaults 0: must be set unless
   * UseBoundingBox). */
  vtkSetMacro(NearDepth, double);
  vtkGetMacro(NearDepth, double);
  vtkSetMacro(FarDepth, double);
  vtkGetMacro(FarDepth, double);
  ///@}

  ///@{
  /** Take the depth range from Bounds (xmin, xmax, ymin, ymax, zmin, zmax) instead (default
   * off); vtkVisualHull also clips the hull to them. */
  vtkSetMacro(UseBoundingBox, bool);
  vtkGetMacro(UseBoundingBox, bool);
  vtkBooleanMacro(UseBoundingBox, bool);
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

protected:
  vtkSilhouetteAlgorithm();
  ~vtkSilhouetteAlgorithm() override;

  std::string CameraFileName;
  double Threshold;
  bool Invert;
  int OpenSize;
  int CloseSize;
  double Tolerance;
  double MinimumArea;
  double NearDepth;
  double FarDepth;
  bool UseBoundingBox;
  double Bounds[6];

private:
  vtkSilhouetteAlgorithm(const vtkSilhouetteAlgorithm&) = delete;
  void operator=(const vtkSilhouetteAlgorithm&) = delete;
};

#endif
