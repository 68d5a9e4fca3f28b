// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGPointClassifier
 * @brief   the points of a point set inside a CSG solid: a tree, or a closed mesh
 *
 * Input 0 is any vtkPointSet (a point cloud read through PCL, a scan, a mesh's
 * points); input 1 the solid: a vtkCSGTree, whose primitives decide membership
 * with the tree pruned by the node bounds per block of nearby points
 * (csgPointMembership.h), or a closed, consistently oriented vtkPolyData, decided
 * by the n-ary boolean kernel's exact winding number (positive rule, so
 * overlapping shells are one solid).
 *
 * With ExtractPoints on (the default) the output holds the points inside (or
 * outside, with InsideOut) with all of their point data, and one vertex cell
 * each when GenerateVertices is on; with it off, every point with an `Inside`
 * array (unsigned char, 1 inside, else 0). Points with a non-finite
 * coordinate (the NaN pixels of depth frames) are on neither side: never
 * extracted, `Inside` 0. Field data: `PointsInside`, `PointsOutside`,
 * `PointsSkipped` and `Seconds`.
 *
 * In parallel, each piece of the points is classified against the whole solid:
 * input 1 is asked for all of it on every rank.
 *
 * Progress events come from the thread that runs RequestData; setting
 * AbortExecute stops the work and leaves the output empty. A solid that is
 * neither, or a mesh the boolean would refuse, is reported with vtkErrorMacro
 * and gives an empty output.
 *
 * @sa vtkCSGTree vtkNaryBooleanPolyDataFilter vtkExtractPoints
 */
#ifndef vtkCSGPointClassifier_h
#define vtkCSGPointClassifier_h

#include "vtkCSGFiltersCSGTreeModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKCSGFILTERSCSGTREE_EXPORT vtkCSGPointClassifier : public vtkPolyDataAlgorithm
{
public:
  static vtkCSGPointClassifier* New();
  vtkTypeMacro(vtkCSGPointClassifier, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The solid (a vtkCSGTree or a closed vtkPolyData) on input 1. */
  void SetSolidConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSolidData(vtkDataObject* solid) { this->SetInputData(1, solid); }

  ///@{
  /** Output only the points on one side (default on); off: all points with `Inside`. */
  vtkSetMacro(ExtractPoints, bool);
  vtkGetMacro(ExtractPoints, bool);
  vtkBooleanMacro(ExtractPoints, bool);
  ///@}

  ///@{
  /** Extract the points outside instead (default off). */
  vtkSetMacro(InsideOut, bool);
  vtkGetMacro(InsideOut, bool);
  vtkBooleanMacro(InsideOut, bool);
  ///@}

  ///@{
  /** A vertex cell per output point (default on), so the cloud renders. */
  vtkSetMacro(GenerateVertices, bool);
  vtkGetMacro(GenerateVertices, bool);
  vtkBooleanMacro(GenerateVertices, bool);
  ///@}

  ///@{
  /** Worker threads (default 0: all); the output does not depend on it. */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkCSGPointClassifier();
  ~vtkCSGPointClassifier() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool ExtractPoints = true;
  bool InsideOut = false;
  bool GenerateVertices = true;
  int NumberOfThreads = 0;

private:
  vtkCSGPointClassifier(const vtkCSGPointClassifier&) = delete;
  void operator=(const vtkCSGPointClassifier&) = delete;
};

#endif
