// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNaryBooleanPolyDataFilter
 * @brief   boolean function of N closed polygonal meshes in one pass (QuickCSG)
 *
 * Computes f(input 0, ..., input N-1) for a boolean function f given as an
 * expression over 0-based input indices, e.g. "union(0..24) - union(25..49)",
 * "min2" (points inside at least two inputs) or "0 & ~1". The work is done by
 * the VTK-free kernel csg::ComputeNaryBoolean, an output-sensitive KD
 * exploration after Douze, Franco and Raffin, "QuickCSG: Fast Arbitrary Boolean
 * Combinations of N Solids" (2015); this class only converts data.
 *
 * All inputs connect to the single repeatable input port. Each must be a
 * closed, consistently oriented surface of polygons (or triangle strips) with
 * finite coordinates: a 2-manifold, or solids touching along edges (each such
 * edge walked as often one way as the other, as this filter's own output may
 * be); anything else is reported with vtkErrorMacro and gives an empty output.
 *
 * The output shares points between its facets and carries, per cell,
 * `InputIndex` (the input the facet lies on), `InputCellId` (the cell of that
 * input) and `Flipped` (1 where the facet faces the other way than in its
 * input, e.g. the inner side of a subtraction). Its field data holds the
 * kernel's figures: `Errors` (always 0 on an output: the kernel checks every
 * result once, closed and consistently oriented with no inconsistency met, and
 * one that fails is an error with an empty output), `TopologySeconds`, `KdVerticesSeconds`,
 * `FacetsSeconds`, `TotalSeconds`, `KdNodes`, `KdLeaves`, `KdPrunedCells`,
 * `KdCopiedCells`, `KdMaxDepth`, `VerticesByOrder` (3 tuples), `Looplets`,
 * `Threads`, `InputFacets`, `CollapsedFacets` (pieces of no area once rounded),
 * `InvertedFacets` (triangles rounding turned over, kept so that the surface stays closed),
 * `DroppedShells` (input shells that bound nothing by the positive winding rule),
 * `SnapCrossings` (facet pairs of one input that cross only once snapped to the grid),
 * `SplitShells` (inputs added where shells of an input cross each other: each shell an
 * input of its own, the input's winding their sum),
 * `PredicatesFiltered` and `PredicatesExact` (side tests the floating-point filter decided,
 * and those it left to integer arithmetic).
 *
 * With Volumetric on, the inputs need not be closed or free of self-intersections:
 * the same function is evaluated on OpenVDB level sets of VoxelSize (0: the joint
 * box's diagonal over 256) and their zero crossing meshed (csgVolumetricBoolean.h),
 * an approximation with its voxel stated: field data `VoxelSize` and `ErrorEstimate`
 * (half a voxel's diagonal); `InputIndex` is the input whose surface is nearest and
 * `InputCellId` is -1.
 *
 * Progress events come from the thread that runs RequestData; setting
 * AbortExecute from an observer stops the kernel and leaves the output empty.
 *
 * @sa vtkBooleanOperationPolyDataFilter
 */

#ifndef vtkNaryBooleanPolyDataFilter_h
#define vtkNaryBooleanPolyDataFilter_h

#include "vtkCSGFiltersBooleanModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class VTKCSGFILTERSBOOLEAN_EXPORT vtkNaryBooleanPolyDataFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkNaryBooleanPolyDataFilter* New();
  vtkTypeMacro(vtkNaryBooleanPolyDataFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The boolean function over the inputs (default "union"). Grammar: 0-based
   * indices, `|` `&` `-` `^` `~`, parentheses, ranges `a..b` inside
   * `union(...)`, `intersection(...)`, `xor(...)`, `atleast(k, ...)`, and the
   * shorthands `union`, `intersection`, `xor`, `minK` over all inputs.
   */
  vtkSetStdStringFromCharMacro(Expression);
  vtkGetCharFromStdStringMacro(Expression);
  ///@}

  ///@{
  /**
   * Number of worker threads (default 0: all hardware threads). The output
   * does not depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * The volumetric boolean on level sets instead of the exact kernel (default off), for
   * inputs that one refuses: open, self-intersecting.
   */
  vtkSetMacro(Volumetric, bool);
  vtkGetMacro(Volumetric, bool);
  vtkBooleanMacro(Volumetric, bool);
  ///@}

  ///@{
  /** The voxel of the volumetric boolean in world units (default 0: automatic). */
  vtkSetClampMacro(VoxelSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /**
   * KD cells with at most this many facets are solved by brute force
   * (default 20).
   */
  vtkSetClampMacro(LeafSize, int, 1, VTK_INT_MAX);
  vtkGetMacro(LeafSize, int);
  ///@}

  ///@{
  /**
   * Triangulate the output facets (default on); off keeps convex facets as
   * polygons.
   */
  vtkSetMacro(OutputTriangles, bool);
  vtkGetMacro(OutputTriangles, bool);
  vtkBooleanMacro(OutputTriangles, bool);
  ///@}

protected:
  vtkNaryBooleanPolyDataFilter();
  ~vtkNaryBooleanPolyDataFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string Expression;
  int NumberOfThreads;
  int LeafSize;
  bool OutputTriangles;
  bool Volumetric = false;
  double VoxelSize = 0;

private:
  vtkNaryBooleanPolyDataFilter(const vtkNaryBooleanPolyDataFilter&) = delete;
  void operator=(const vtkNaryBooleanPolyDataFilter&) = delete;
};

#endif
