// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVisualHull
 * @brief   visual hull of calibrated silhouettes, all cones intersected in one pass
 *
 * The shape rebuilt from N calibrated views as the intersection of their
 * silhouettes' viewing cones (QuickCSG §9.1): the cones are not intersected
 * two at a time but all together, by the n-ary boolean kernel with the
 * "intersection" function, so the cost follows the output, not N.
 *
 * Two ways in:
 *   - files: CameraFileName (JSON or Middlebury `_par.txt`, see csgCamera.h)
 *     and ImageDirectory (default: the camera file's folder) holding the
 *     images the cameras name; each silhouette as in vtkSilhouetteConeSource
 *     (Threshold, Invert, OpenSize, CloseSize, Tolerance, MinimumArea), each
 *     cone between NearDepth and FarDepth, or, with UseBoundingBox, over the
 *     Bounds' depths and clipped to the Bounds;
 *   - cones: closed polyhedra connected to the repeatable input port (e.g.
 *     from vtkSilhouetteConeSource); when any is connected, the files are not
 *     read.
 *
 * The output is a closed mesh (triangles unless OutputTriangles is off), its
 * cell data `ConeIndex` the view whose cone each facet lies on (the input port's
 * cone, or, for the Bounds' box, the number of views). Its field data holds `Cones`, `ConeFacets`,
 * `SilhouetteSeconds` (reading and contouring images), `ConeSeconds`, `BooleanSeconds`,
 * `TotalSeconds`, the boolean's stage times `TopologySeconds`, `KdVerticesSeconds`,
 * `FacetsSeconds`, and `Errors` (inconsistencies the boolean met). Bad inputs
 * (unreadable or malformed files, an empty silhouette, an open cone) are
 * reported with vtkErrorMacro and leave the output empty. Progress runs over
 * the silhouettes, then the boolean; AbortExecute stops the boolean.
 *
 * @warning A visual hull contains the object but not its concavities, and
 * with few views it may keep ghost parts that no view separates.
 *
 * @sa vtkSilhouetteConeSource vtkNaryBooleanPolyDataFilter
 */

#ifndef vtkVisualHull_h
#define vtkVisualHull_h

#include "vtkCSGFiltersVisualHullModule.h" // for export macro
#include "vtkSilhouetteAlgorithm.h"

#include <string> // for std::string

class VTKCSGFILTERSVISUALHULL_EXPORT vtkVisualHull : public vtkSilhouetteAlgorithm
{
public:
  static vtkVisualHull* New();
  vtkTypeMacro(vtkVisualHull, vtkSilhouetteAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The folder of the camera file's images (default none: the camera file's folder). */
  vtkSetStdStringFromCharMacro(ImageDirectory);
  vtkGetCharFromStdStringMacro(ImageDirectory);
  ///@}

  ///@{
  /** Worker threads of the boolean (default 0: all); the output does not depend on it. */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /** Triangulate the output (default on); off keeps convex facets as polygons. */
  vtkSetMacro(OutputTriangles, bool);
  vtkGetMacro(OutputTriangles, bool);
  vtkBooleanMacro(OutputTriangles, bool);
  ///@}

protected:
  vtkVisualHull();
  ~vtkVisualHull() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string ImageDirectory;
  int NumberOfThreads;
  bool OutputTriangles;

private:
  vtkVisualHull(const vtkVisualHull&) = delete;
  void operator=(const vtkVisualHull&) = delete;
};

#endif
