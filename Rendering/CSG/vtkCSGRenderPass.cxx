// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGRenderPass.h"

#include "vtkCamera.h"
#include "vtkHardwareSelector.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkCSGRenderPass);
vtkCxxSetObjectMacro(vtkCSGRenderPass, DelegatePass, vtkRenderPass);

//------------------------------------------------------------------------------
vtkCSGRenderPass::vtkCSGRenderPass()
  : DelegatePass(vtkRenderStepsPass::New())
{
}

//------------------------------------------------------------------------------
vtkCSGRenderPass::~vtkCSGRenderPass()
{
  this->SetDelegatePass(nullptr);
}

//------------------------------------------------------------------------------
void vtkCSGRenderPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  vtkRenderer* renderer = s->GetRenderer();
  vtkHardwareSelector* selector = renderer->GetSelector();
  if (!selector)
  {
    if (this->DelegatePass)
    {
      this->DelegatePass->Render(s);
      this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    }
    return;
  }
  // The selector's pass: what vtkRenderer::UpdateGeometry does without a custom pass.
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!context)
  {
    vtkErrorMacro("Hardware selection needs a vtkOpenGLRenderWindow.");
    return;
  }
  renderer->GetActiveCamera()->Render(renderer); // viewport, scissor, clear
  vtkOpenGLState* state = context->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  state->vtkglEnable(GL_DEPTH_TEST);
  this->NumberOfRenderedProps =
    selector->Render(renderer, s->GetPropArray(), s->GetPropArrayCount());
}

//------------------------------------------------------------------------------
void vtkCSGRenderPass::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
void vtkCSGRenderPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass:";
  if (this->DelegatePass)
  {
    os << "\n";
    this->DelegatePass->PrintSelf(os, indent.GetNextIndent());
  }
  else
  {
    os << " (none)\n";
  }
}
