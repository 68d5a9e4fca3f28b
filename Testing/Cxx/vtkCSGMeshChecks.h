// SPDX-License-Identifier: BSD-3-Clause
// The mesh measures every module's VTK-level tests check results with, all by VTK's own
// filters (independent of the kernel): enclosed volume and open or non-manifold edges.
#ifndef vtkCSGMeshChecks_h
#define vtkCSGMeshChecks_h

#include "vtkFeatureEdges.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

namespace vtkCSGTesting
{
inline double Volume(vtkPolyData* mesh)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(mesh);
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(triangles->GetOutputPort());
  mass->Update();
  return mass->GetVolume();
}

/** Boundary plus non-manifold edges (0 for a closed 2-manifold with shared points). */
inline vtkIdType CountOpenEdges(vtkPolyData* mesh)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(mesh);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}
}

#endif
