// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGTreeRepresentation.h"

#include "vtkActor.h"
#include "vtkCSGTree.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCSGMapper.h"
#include "vtkOutlineSource.h"
#include "vtkPVRenderView.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCSGTreeRepresentation);

//------------------------------------------------------------------------------
vtkCSGTreeRepresentation::vtkCSGTreeRepresentation()
{
  vtkMath::UninitializeBounds(this->Bounds);
  this->Mapper->SetInputData(this->Tree);
  this->Actor->SetMapper(this->Mapper);
}

//------------------------------------------------------------------------------
vtkCSGTreeRepresentation::~vtkCSGTreeRepresentation() = default;

//------------------------------------------------------------------------------
int vtkCSGTreeRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCSGTree");
  // As every ParaView representation: it exists before its input is connected.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkCSGTreeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Tree->Initialize();
  this->Outline->Initialize();
  vtkMath::UninitializeBounds(this->Bounds);
  vtkCSGTree* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkCSGTree::GetData(inputVector[0], 0)
    : nullptr;
  if (input && !input->IsEmpty())
  {
    this->Tree->ShallowCopy(input);
    double bounds[6];
    this->Tree->GetBounds(bounds);
    bool finite = true;
    for (int i = 0; i < 6; i += 2)
    {
      finite &=
        std::isfinite(bounds[i]) && std::isfinite(bounds[i + 1]) && bounds[i] <= bounds[i + 1];
    }
    // Halfspaces make unbounded trees: they are drawn, but cannot frame a camera.
    if (finite)
    {
      std::copy(bounds, bounds + 6, this->Bounds);
      vtkNew<vtkOutlineSource> outline;
      outline->SetBounds(bounds);
      outline->Update();
      this->Outline->ShallowCopy(outline->GetOutput());
    }
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkCSGTreeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0; // hidden
  }
  if (request == vtkPVView::REQUEST_UPDATE())
  {
    // Every rank sets a piece, empty or not, so that all take part in the delivery alike.
    vtkPVView::SetPiece(inInfo, this, this->Outline);
    if (vtkMath::AreBoundsInitialized(this->Bounds))
    {
      vtkPVRenderView::SetGeometryBounds(inInfo, this, this->Bounds, this->Actor->GetMatrix());
    }
    // The tree is only where the pipeline made it: never render it on a client.
    vtkPVRenderView::SetRequiresDistributedRendering(inInfo, this, true);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkCSGTreeRepresentation::AddToView(vtkView* view)
{
  vtkPVRenderView* renderView = vtkPVRenderView::SafeDownCast(view);
  if (!renderView)
  {
    return false;
  }
  renderView->GetRenderer()->AddActor(this->Actor);
  renderView->RegisterPropForHardwareSelection(this, this->Actor);
  return this->Superclass::AddToView(view);
}

//------------------------------------------------------------------------------
bool vtkCSGTreeRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* renderView = vtkPVRenderView::SafeDownCast(view);
  if (!renderView)
  {
    return false;
  }
  renderView->GetRenderer()->RemoveActor(this->Actor);
  renderView->UnRegisterPropForHardwareSelection(this, this->Actor);
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetVisibility(bool visible)
{
  this->Actor->SetVisibility(visible);
  this->Superclass::SetVisibility(visible);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetDiffuseColor(double r, double g, double b)
{
  this->Actor->GetProperty()->SetDiffuseColor(r, g, b);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetSpecularColor(double r, double g, double b)
{
  this->Actor->GetProperty()->SetSpecularColor(r, g, b);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetAmbient(double value)
{
  this->Actor->GetProperty()->SetAmbient(value);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetDiffuse(double value)
{
  this->Actor->GetProperty()->SetDiffuse(value);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetSpecular(double value)
{
  this->Actor->GetProperty()->SetSpecular(value);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetSpecularPower(double value)
{
  this->Actor->GetProperty()->SetSpecularPower(value);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetPosition(double x, double y, double z)
{
  this->Actor->SetPosition(x, y, z);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetOrientation(double x, double y, double z)
{
  this->Actor->SetOrientation(x, y, z);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetScale(double x, double y, double z)
{
  this->Actor->SetScale(x, y, z);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetPickable(int pickable)
{
  this->Actor->SetPickable(pickable);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::SetMaxTreeHeight(int height)
{
  this->Mapper->SetMaxTreeHeight(height);
}

//------------------------------------------------------------------------------
void vtkCSGTreeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Primitives: " << this->Tree->GetNumberOfPrimitives() << "\n";
  os << indent << "Bounds: (" << this->Bounds[0] << ", " << this->Bounds[1] << ", "
     << this->Bounds[2] << ", " << this->Bounds[3] << ", " << this->Bounds[4] << ", "
     << this->Bounds[5] << ")\n";
  os << indent << "Mapper: " << this->Mapper.Get() << "\n";
  os << indent << "Actor: " << this->Actor.Get() << "\n";
}
