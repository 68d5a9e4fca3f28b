// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGRenderPass
 * @brief   outermost pass of a renderer that shows CSG actors, with hardware selection
 *
 * Renders its delegate pass (by default a vtkRenderStepsPass: camera, lights,
 * opaque, translucent, volumes, overlays), in which vtkCSGActor and other
 * props draw themselves. Install it with vtkRenderer::SetPass, as the
 * outermost pass of the chain, and put any other chain under it as delegate.
 *
 * VTK 9.1's vtkOpenGLRenderer calls the installed pass even while a
 * vtkHardwareSelector is capturing, and none of VTK's passes calls the
 * selector, so a renderer with a custom pass selects nothing. While the
 * renderer has a selector, this pass instead sets up the camera (viewport,
 * scissor, clear) and hands the props to vtkHardwareSelector::Render, in which
 * each mapper, vtkOpenGLCSGMapper included, draws the selector's pass.
 *
 * @sa vtkCSGActor vtkOpenGLCSGMapper vtkHardwareSelector vtkRenderStepsPass
 */

#ifndef vtkCSGRenderPass_h
#define vtkCSGRenderPass_h

#include "vtkCSGRenderingCSGModule.h" // for export macro
#include "vtkOpenGLRenderPass.h"

class VTKCSGRENDERINGCSG_EXPORT vtkCSGRenderPass : public vtkOpenGLRenderPass
{
public:
  static vtkCSGRenderPass* New();
  vtkTypeMacro(vtkCSGRenderPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;

  void ReleaseGraphicsResources(vtkWindow* window) override;

  ///@{
  /**
   * The pass that renders the scene when no selector is active (default: a
   * vtkRenderStepsPass). Without one, only selections are drawn.
   */
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  ///@}

protected:
  vtkCSGRenderPass();
  ~vtkCSGRenderPass() override;

  vtkRenderPass* DelegatePass;

private:
  vtkCSGRenderPass(const vtkCSGRenderPass&) = delete;
  void operator=(const vtkCSGRenderPass&) = delete;
};

#endif
