// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOpenGLCSGMapper
 * @brief   ray traces a vtkCSGTree per fragment in VTK's OpenGL2 backend
 *
 * The GPU side of Ulyanov, Bogolepov and Turlapov, "Spatially efficient tree
 * layout for GPU ray-tracing of CSG scenes" (§2.1): the tree is flattened
 * (csgGpuLayout.h) into three texture buffers, the back faces of the tree's
 * bounding box are drawn (a quad over the viewport for an unbounded tree), and
 * each of their fragments runs the iterative stack traversal
 * (glsl/vtkCSGTraversalFS.glsl, the twin of csgTraversal.cxx) on its camera
 * ray, from the near to the far plane, with an AABB test per node. Pixels off
 * the box's footprint cost nothing; back faces (with depth clamping) cover the
 * footprint with the camera inside the box too.
 *
 * Use it through vtkCSGActor (or with a plain vtkActor): the actor's matrix
 * places the tree, its property gives the Phong coefficients and the colour of
 * primitives without a colour attribute; the renderer's lights light it. The
 * fragment depth is the hit point's, so CSG trees and polygonal actors occlude
 * each other per pixel. Pixels whose ray misses are discarded.
 *
 * Satellites mode (AddObject, AddInstance) draws many independent trees, each
 * with its own transform, under a top-level BVH (csgTopLevelBVH.h) that the
 * shader walks; Shadows adds hard shadows from the renderer's lights.
 *
 * The stacks are sized from the tree height at shader build time. A tree
 * higher than MaxTreeHeight is not drawn and reports an error: optimize it
 * (vtkCSGTreeOptimizer) or raise MaxTreeHeight.
 *
 * While a vtkHardwareSelector is active it draws the selector's passes as
 * vtkOpenGLPolyDataMapper does: the prop, composite and process colours, and
 * the primitive id as the cell id (no point ids). With a custom render pass
 * installed, make vtkCSGRenderPass the outermost one, or selections stay empty
 * (VTK 9.1).
 *
 * @warning Positional lights have no cone and no attenuation.
 *
 * @sa vtkCSGActor vtkCSGRenderPass vtkCSGIdBuffer vtkCSGTree vtkCSGReferenceRenderer
 */

#ifndef vtkOpenGLCSGMapper_h
#define vtkOpenGLCSGMapper_h

#include "vtkCSGRenderingCSGModule.h" // for export macro
#include "vtkMapper.h"

#include <memory> // for std::unique_ptr

class vtkCSGTree;
class vtkMatrix4x4;
class vtkShaderProgram;

class VTKCSGRENDERINGCSG_EXPORT vtkOpenGLCSGMapper : public vtkMapper
{
public:
  static vtkOpenGLCSGMapper* New();
  vtkTypeMacro(vtkOpenGLCSGMapper, vtkMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The tree to draw (input port 0). */
  void SetInputData(vtkCSGTree* tree);
  vtkCSGTree* GetInputTree();
  ///@}

  ///@{
  /**
   * Highest tree the traversal stacks are built for (default 64, the paper's
   * optimized trees stay under 25). Each level costs every fragment about ten
   * 32-bit values of stack; the program is rebuilt per 8 levels of height.
   */
  vtkSetClampMacro(MaxTreeHeight, int, 0, 4096);
  vtkGetMacro(MaxTreeHeight, int);
  ///@}

  ///@{
  /**
   * Satellites mode (Ulyanov, Bogolepov, Turlapov §4): independent trees
   * (objects), each placed any number of times by its own world-from-object
   * matrix (instances), under a top-level BVH that is rebuilt whenever a
   * matrix or an object changes, so that objects can move every frame. While
   * there are instances the mapper draws them and ignores its input tree; the
   * nearest hit over the instances wins. Primitive ids (id buffer, selection)
   * are global: instance after instance, each instance's primitives in its
   * object's order, as csg::ObjectScene::Flatten numbers them. Objects must be
   * finalized trees. AddObject returns the object's index, AddInstance the
   * instance's; both give -1 with an error for a missing tree, an unknown
   * object or a matrix that is not an invertible affine map, as
   * SetInstanceMatrix then returns false.
   */
  int AddObject(vtkCSGTree* object);
  int AddInstance(int object, vtkMatrix4x4* worldFromObject);
  bool SetInstanceMatrix(int instance, vtkMatrix4x4* worldFromObject);
  int GetNumberOfObjects();
  int GetNumberOfInstances();
  void RemoveAllObjects(); // and their instances
  ///@}

  ///@{
  /**
   * Hard shadows (default off): each lit point traces one more ray toward each
   * light, through all trees of the mapper (not other actors), and a blocked
   * light adds neither diffuse nor specular there. Costs a program build on
   * change and up to one traversal per light per pixel.
   */
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  ///@}

  void Render(vtkRenderer* ren, vtkActor* actor) override;

  /**
   * Draws (primitive id, face id, distance from the camera, propIndex) as
   * floats into the bound framebuffer instead of colours, for vtkCSGIdBuffer.
   * The current GL viewport stands for the renderer's. Returns false where
   * nothing could be drawn.
   */
  bool RenderIds(vtkRenderer* ren, vtkActor* actor, int propIndex);

  void ReleaseGraphicsResources(vtkWindow* window) override;

  /**
   * Bounds of the tree (of all instances, in satellites mode) in the actor's
   * model coordinates; nullptr (unknown, so that the camera reset and the
   * culler ignore it) for an empty or unbounded tree.
   */
  double* GetBounds() override;
  using vtkMapper::GetBounds;

  /** Draws into vtkHardwareSelector's passes: cell ids are primitive ids. */
  bool GetSupportsSelection() override { return true; }

  bool HasOpaqueGeometry() override { return true; }
  bool HasTranslucentPolygonalGeometry() override { return false; }

protected:
  vtkOpenGLCSGMapper();
  ~vtkOpenGLCSGMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  int MaxTreeHeight;
  bool Shadows;

private:
  vtkOpenGLCSGMapper(const vtkOpenGLCSGMapper&) = delete;
  void operator=(const vtkOpenGLCSGMapper&) = delete;

  /** Uploads the tree when it changed and readies the program for its height. */
  vtkShaderProgram* Prepare(vtkRenderer* ren);
  /** What the fragments write: colour (the default), ids, or a hardware selection pass. */
  struct DrawMode
  {
    bool Ids = false;
    int PropIndex = 0;
    int SelectionPass = 0; // csgSelectionPass of vtkCSGTraversalFS.glsl
    float SelectionColor[3] = { 0, 0, 0 };
  };
  void Draw(vtkRenderer* ren, vtkActor* actor, vtkShaderProgram* program, const DrawMode& mode);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
