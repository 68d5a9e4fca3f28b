// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGActor
 * @brief   a prop that ray traces a vtkCSGTree next to a renderer's other actors
 *
 * A vtkActor whose mapper is a vtkOpenGLCSGMapper, made with the actor: add it
 * to a renderer beside polygonal actors and interact with the usual
 * vtkRenderWindowInteractor. The actor's matrix places the tree, its property
 * shades it; trees and polygons occlude each other per pixel. With
 * vtkHardwareSelector (or vtkRenderer::PickProp) the selected cell ids are the
 * tree's primitive ids.
 *
 * @sa vtkOpenGLCSGMapper vtkCSGRenderPass vtkCSGIdBuffer
 */

#ifndef vtkCSGActor_h
#define vtkCSGActor_h

#include "vtkCSGRenderingCSGModule.h" // for export macro
#include "vtkOpenGLActor.h"

class vtkCSGTree;
class vtkOpenGLCSGMapper;

class VTKCSGRENDERINGCSG_EXPORT vtkCSGActor : public vtkOpenGLActor
{
public:
  static vtkCSGActor* New();
  vtkTypeMacro(vtkCSGActor, vtkOpenGLActor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The tree to draw, given to the mapper as its input data. */
  void SetTree(vtkCSGTree* tree);
  vtkCSGTree* GetTree();
  ///@}

  /** The actor's mapper as the CSG mapper it is; nullptr if another mapper was set. */
  vtkOpenGLCSGMapper* GetCSGMapper();

protected:
  vtkCSGActor();
  ~vtkCSGActor() override;

private:
  vtkCSGActor(const vtkCSGActor&) = delete;
  void operator=(const vtkCSGActor&) = delete;
};

#endif
