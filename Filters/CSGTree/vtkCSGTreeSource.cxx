// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGTreeSource.h"

#include "vtkCSGTree.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include "csgPaperScenes.h"

vtkStandardNewMacro(vtkCSGTreeSource);

//------------------------------------------------------------------------------
vtkCSGTreeSource::vtkCSGTreeSource()
  : Scene(CITY)
  , Size(1000)
  , Seed(1)
  , Time(0)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkCSGTreeSource::~vtkCSGTreeSource() = default;

//------------------------------------------------------------------------------
int vtkCSGTreeSource::GetPaperSize(int scene, int variant)
{
  return csg::PaperSceneSize(static_cast<csg::PaperScene>(scene), variant);
}

//------------------------------------------------------------------------------
void vtkCSGTreeSource::SetSeedAsIdType(vtkIdType seed)
{
  if (seed < 0)
  {
    vtkErrorMacro("Seed " << seed << " is negative: seeds are 64-bit unsigned integers.");
    return;
  }
  this->SetSeed(static_cast<vtkTypeUInt64>(seed));
}

//------------------------------------------------------------------------------
int vtkCSGTreeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkCSGTree* output = vtkCSGTree::GetData(outputVector);
  output->Initialize();
  switch (this->Scene)
  {
    case CITY:
      output->SetScene(csg::MakeCity(this->Size, this->Seed));
      break;
    case CHEESE:
      output->SetScene(csg::MakeCheese(this->Size, this->Seed));
      break;
    default:
    {
      csg::SatelliteScene satellites = csg::MakeSatellites(this->Size, this->Seed);
      satellites.SetTime(this->Time);
      output->SetScene(satellites.Flatten());
      break;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkCSGTreeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const names[] = { "City", "Cheese", "Satellites" };
  os << indent << "Scene: " << names[this->Scene] << "\n";
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Time: " << this->Time << "\n";
}
