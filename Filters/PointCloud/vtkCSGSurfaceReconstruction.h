// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGSurfaceReconstruction
 * @brief   closed solid from a scanned point cloud, ready for the exact boolean
 *
 * The input's points (any vtkPointSet; non-finite points are skipped) with their point data
 * normals when it has them (the active normals, else an array named "Normals", else the
 * one-component arrays normal_x, normal_y and normal_z of a .pcd's fields), else
 * normals estimated by PCL from each point's NormalNeighbours nearest, pointed toward
 * Viewpoint when UseViewpoint is on (a depth camera's position), else away from the cloud's
 * centroid (a scan all round an object). PCL's Poisson reconstruction at octree Depth makes
 * a surface, which CGAL's polygon mesh processing cleans into what
 * vtkNaryBooleanPolyDataFilter takes: the largest piece, closed (holes the extraction left
 * triangulated), outward, with no self-intersection. A cloud that cannot make one (too few points,
 * an open or self-intersecting surface) is reported with vtkErrorMacro and leaves the output empty.
 *
 * The output is triangles; its field data holds `NormalsEstimated` (0 or 1),
 * `PoissonTriangles`, `RemovedComponents`, `RemovedTriangles`, `FilledHoles`, `NormalsSeconds`,
 * `ReconstructionSeconds`, `CleaningSeconds`. Progress runs over the stages; AbortExecute
 * is honoured between them.
 *
 * @sa vtkNaryBooleanPolyDataFilter vtkCSGPointClassifier
 */

#ifndef vtkCSGSurfaceReconstruction_h
#define vtkCSGSurfaceReconstruction_h

#include "vtkCSGFiltersPointCloudModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKCSGFILTERSPOINTCLOUD_EXPORT vtkCSGSurfaceReconstruction : public vtkPolyDataAlgorithm
{
public:
  static vtkCSGSurfaceReconstruction* New();
  vtkTypeMacro(vtkCSGSurfaceReconstruction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The Poisson octree's depth (default 8): features down to the box over 2^Depth. */
  vtkSetClampMacro(Depth, int, 1, 12);
  vtkGetMacro(Depth, int);
  ///@}

  ///@{
  /** Neighbours whose plane gives a point's normal when the input has none (default 16). */
  vtkSetClampMacro(NormalNeighbours, int, 3, 1000);
  vtkGetMacro(NormalNeighbours, int);
  ///@}

  ///@{
  /** Estimated normals point toward Viewpoint (on) or away from the centroid (off, default). */
  vtkSetMacro(UseViewpoint, bool);
  vtkGetMacro(UseViewpoint, bool);
  vtkBooleanMacro(UseViewpoint, bool);
  vtkSetVector3Macro(Viewpoint, double);
  vtkGetVector3Macro(Viewpoint, double);
  ///@}

  ///@{
  /** Worker threads of PCL's stages (default 0: all). */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkCSGSurfaceReconstruction();
  ~vtkCSGSurfaceReconstruction() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  // Defaults from csg::PoissonSurfaceOptions.
  int Depth;
  int NormalNeighbours;
  bool UseViewpoint;
  double Viewpoint[3];
  int NumberOfThreads;

private:
  vtkCSGSurfaceReconstruction(const vtkCSGSurfaceReconstruction&) = delete;
  void operator=(const vtkCSGSurfaceReconstruction&) = delete;
};

#endif
