// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGTree
 * @brief   a CSG tree of primitive solids as a VTK data object
 *
 * Holds a finalized csg::Scene of the VTK-free kernel (csgScene.h): primitives
 * (sphere, box, cylinder, cone, torus, halfspace, each with an optional affine
 * transform), binary union / intersection / difference nodes, a root, and the
 * per-node bounds (the BVH over the tree). The scene is immutable once set, so
 * ShallowCopy shares it and DeepCopy copies it. Trees read from OpenSCAD's
 * `.csg` also carry each primitive's $fn, $fa and $fs, which only meshing uses.
 *
 * VTK 9.1's vtkDataObjectTypes cannot create this type by name: algorithms
 * that produce it create it in RequestDataObject (see vtkCSGTreeAlgorithm).
 *
 * @sa vtkCSGTreeAlgorithm vtkCSGTreeReader vtkCSGReferenceRenderer
 */

#ifndef vtkCSGTree_h
#define vtkCSGTree_h

#include "vtkCSGFiltersCSGTreeModule.h" // for export macro
#include "vtkDataObject.h"

#include <memory> // for std::shared_ptr
#include <vector> // for std::vector

namespace csg
{
struct Scene;
struct OpenSCADFacets;
}

class VTKCSGFILTERSCSGTREE_EXPORT vtkCSGTree : public vtkDataObject
{
public:
  static vtkCSGTree* New();
  vtkTypeMacro(vtkCSGTree, vtkDataObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Back to an empty tree (no primitives, no root) and empty field data. */
  void Initialize() override;

  void ShallowCopy(vtkDataObject* src) override;
  void DeepCopy(vtkDataObject* src) override;

  /** Kibibytes used by the scene and the field data. */
  unsigned long GetActualMemorySize() override;

  ///@{
  /**
   * Axis-aligned bounds of the root solid (xmin, xmax, ymin, ymax, zmin,
   * zmax), infinite along unbounded directions of halfspaces; uninitialized
   * (vtkMath::UninitializeBounds) for an empty tree.
   */
  void GetBounds(double bounds[6]);
  double* GetBounds() VTK_SIZEHINT(6);
  ///@}

  vtkIdType GetNumberOfPrimitives();
  vtkIdType GetNumberOfNodes();

  /** Longest root-to-leaf path in edges; -1 for an empty tree. */
  int GetHeight();

  /** True when there is no root. */
  bool IsEmpty();

  /**
   * The kernel scene, for C++ users (include csgScene.h and link
   * csgTreeKernel). Never null; empty after Initialize.
   */
  const csg::Scene& GetScene() const { return *this->Scene; }

  /**
   * Takes a scene on which csg::Scene::Finalize() succeeded (checked by the
   * caller: parents and bounds must be current).
   */
  void SetScene(csg::Scene&& scene);

  /**
   * OpenSCAD's facet controls, one per primitive, for C++ users as GetScene
   * (include csgSceneOpenSCAD.h). Set by vtkCSGTreeReader for `.csg` files and
   * kept by vtkCSGTreeOptimizer, which keeps the primitives; empty otherwise,
   * and after SetScene. vtkCSGTreeToPolyData tessellates with them.
   */
  const std::vector<csg::OpenSCADFacets>& GetOpenSCADFacets() const;
  void SetOpenSCADFacets(std::vector<csg::OpenSCADFacets> facets);

  ///@{
  /** Retrieve an instance of this class from an information object. */
  static vtkCSGTree* GetData(vtkInformation* info);
  static vtkCSGTree* GetData(vtkInformationVector* v, int i = 0);
  ///@}

  /**
   * Whether the request in `outInfo` is for a piece other than 0. Tree sources and readers fill
   * piece 0 only, so filters take an empty input tree there as expected, not as an error.
   */
  static bool IsLaterPiece(vtkInformation* outInfo);

protected:
  vtkCSGTree();
  ~vtkCSGTree() override;

  std::shared_ptr<const csg::Scene> Scene;
  std::shared_ptr<const std::vector<csg::OpenSCADFacets>> Facets;
  double Bounds[6];

private:
  vtkCSGTree(const vtkCSGTree&) = delete;
  void operator=(const vtkCSGTree&) = delete;
};

#endif
