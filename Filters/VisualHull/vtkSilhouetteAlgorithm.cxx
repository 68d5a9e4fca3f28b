// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSilhouetteAlgorithm.h"

//------------------------------------------------------------------------------
vtkSilhouetteAlgorithm::vtkSilhouetteAlgorithm()
  : Threshold(127)
  , Invert(false)
  , OpenSize(0)
  , CloseSize(0)
  , Tolerance(1)
  , MinimumArea(4)
  , NearDepth(0)
  , FarDepth(0)
  , UseBoundingBox(false)
  , Bounds{ 0, 0, 0, 0, 0, 0 }
{
}

vtkSilhouetteAlgorithm::~vtkSilhouetteAlgorithm() = default;

//------------------------------------------------------------------------------
void vtkSilhouetteAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraFileName: " << this->CameraFileName << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Invert: " << (this->Invert ? "On" : "Off") << "\n";
  os << indent << "OpenSize: " << this->OpenSize << "\n";
  os << indent << "CloseSize: " << this->CloseSize << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MinimumArea: " << this->MinimumArea << "\n";
  os << indent << "NearDepth: " << this->NearDepth << "\n";
  os << indent << "FarDepth: " << this->FarDepth << "\n";
  os << indent << "UseBoundingBox: " << (this->UseBoundingBox ? "On" : "Off") << "\n";
  os << indent << "Bounds:";
  for (double bound : this->Bounds)
  {
    os << " " << bound;
  }
  os << "\n";
}
