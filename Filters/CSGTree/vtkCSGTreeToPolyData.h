// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGTreeToPolyData
 * @brief   the exact boundary mesh of a CSG tree: tessellated primitives, n-ary booleans
 *
 * One model, both ways: the vtkCSGTree that vtkCSGReferenceRenderer ray traces
 * becomes its boundary mesh. Each primitive is tessellated into a closed
 * polyhedron (csgPrimitiveTessellation.h; a halfspace is cut to a box around
 * the scene), and the tree becomes n-ary expressions over those meshes, run
 * through the QuickCSG kernel bottom-up with the paper's grouping factor G
 * (csgTreeToMesh.h, Douze, Franco and Raffin 2015, §9.2).
 *
 * Curved primitives get Resolution segments per full circle, or, with
 * ChordTolerance > 0, as many as keep every chord within that distance of its
 * arc. Trees read from OpenSCAD's `.csg` carry $fn, $fa and $fs per primitive
 * (vtkCSGTree::GetOpenSCADFacets); with UseOpenSCADFacets on (the default)
 * each primitive is tessellated with its own, so meshes match OpenSCAD's.
 *
 * Output cell data: `PrimitiveId` and `FaceId` (int), the ray tracer's ids of
 * the primitive face each facet lies on, so a pixel picked in the preview maps
 * to facets of the mesh, and `Flipped` (unsigned char, 1 where the facet faces
 * away from its primitive's outside, e.g. inside a difference). Field data:
 * `Booleans` (n-ary operations run), `Errors` (kernel inconsistencies, summed),
 * `WholeTreeAtOnce` (1 where a boolean refused an intermediate result and the
 * tree was meshed again as one n-ary function) and `Seconds`. Facets are triangles where a boolean
 * ran; a tree of one primitive keeps its tessellation's polygons.
 *
 * Progress events come from the thread that runs RequestData; setting
 * AbortExecute from an observer stops the kernel and leaves the output empty.
 * An empty tree or a failing boolean is reported with vtkErrorMacro and gives
 * an empty output.
 *
 * @sa vtkCSGTree vtkNaryBooleanPolyDataFilter vtkCSGReferenceRenderer
 */

#ifndef vtkCSGTreeToPolyData_h
#define vtkCSGTreeToPolyData_h

#include "vtkCSGFiltersCSGTreeModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKCSGFILTERSCSGTREE_EXPORT vtkCSGTreeToPolyData : public vtkPolyDataAlgorithm
{
public:
  static vtkCSGTreeToPolyData* New();
  vtkTypeMacro(vtkCSGTreeToPolyData, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Segments of a full circle when ChordTolerance is 0 (default 32, at least 3). */
  vtkSetClampMacro(Resolution, int, 3, 4096);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Largest distance from a chord to its arc, in world units (default 0: use
   * Resolution).
   */
  vtkSetClampMacro(ChordTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ChordTolerance, double);
  ///@}

  ///@{
  /**
   * Tessellate with OpenSCAD's $fn/$fa/$fs where the tree carries them
   * (default on).
   */
  vtkSetMacro(UseOpenSCADFacets, bool);
  vtkGetMacro(UseOpenSCADFacets, bool);
  vtkBooleanMacro(UseOpenSCADFacets, bool);
  ///@}

  ///@{
  /**
   * The grouping factor G (default 8, the paper's optimum on OpenSCAD models):
   * a subtree is computed once it holds G meshes or more; 2 is binary
   * evaluation, 0 means infinity (the whole tree as one n-ary function).
   * Intermediate results are rounded to doubles; where that leaves one the next
   * boolean refuses (a fin flat on its grid), the whole tree is computed again
   * as one n-ary function, exact until the end.
   */
  vtkSetClampMacro(GroupingFactor, int, 0, VTK_INT_MAX);
  vtkGetMacro(GroupingFactor, int);
  ///@}

  ///@{
  /** Worker threads of the booleans (default 0: all); the output does not depend on it. */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkCSGTreeToPolyData();
  ~vtkCSGTreeToPolyData() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Resolution;
  double ChordTolerance;
  bool UseOpenSCADFacets;
  int GroupingFactor;
  int NumberOfThreads;

private:
  vtkCSGTreeToPolyData(const vtkCSGTreeToPolyData&) = delete;
  void operator=(const vtkCSGTreeToPolyData&) = delete;
};

#endif
