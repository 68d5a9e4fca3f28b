// SPDX-License-Identifier: BSD-3-Clause
// Checks and small scenes shared by the vtkCSGTree module tests.
#ifndef vtkCSGTreeTestUtilities_h
#define vtkCSGTreeTestUtilities_h

#include "vtkCSGTestChecks.h"

#include "vtkCSGTree.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include "csgPrimitiveIntersection.h"
#include "csgScene.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

namespace vtkCSGTreeTest
{
using vtkCSGTesting::Check;
using vtkCSGTesting::ErrorObserver;

/** The scene, finalized, as a data object. */
inline vtkSmartPointer<vtkCSGTree> MakeTree(csg::Scene scene)
{
  scene.Finalize();
  auto tree = vtkSmartPointer<vtkCSGTree>::New();
  tree->SetScene(std::move(scene));
  return tree;
}

/** The ray of pixel (i, j) by unprojecting its centre through vtkCamera's matrices. */
inline csg::Ray UnprojectedRay(vtkCamera* camera, int width, int height, int i, int j)
{
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1, 1));
  inverse->Invert();
  const double x = 2.0 * (i + 0.5) / width - 1.0, y = 2.0 * (j + 0.5) / height - 1.0;
  double nearPoint[4] = { x, y, -1, 1 }, farPoint[4] = { x, y, 1, 1 };
  inverse->MultiplyPoint(nearPoint, nearPoint);
  inverse->MultiplyPoint(farPoint, farPoint);
  const csg::Vec3 n = (1.0 / nearPoint[3]) * csg::Vec3(nearPoint),
                  f = (1.0 / farPoint[3]) * csg::Vec3(farPoint);
  return { csg::Vec3(camera->GetPosition()), csg::Normalized(f - n) };
}

/** A unit cube minus a sphere at its corner (x, y, z) = (1, 1, 1), unioned with a torus. */
inline csg::Scene SmallScene()
{
  csg::Scene s;
  const int32_t cube =
    s.AddLeaf(s.AddPrimitive(csg::MakeBox(csg::Vec3(0, 0, 0), csg::Vec3(1, 1, 1))));
  const int32_t ball = s.AddLeaf(s.AddPrimitive(csg::MakeSphere(csg::Vec3(1, 1, 1), 0.5)));
  const int32_t ring =
    s.AddLeaf(s.AddPrimitive(csg::MakeTorus(csg::Vec3(0.5, 0.5, 2), csg::Vec3(0, 0, 1), 0.6, 0.2)));
  s.Root = s.AddOperation(
    csg::NodeType::Union, s.AddOperation(csg::NodeType::Difference, cube, ball), ring);
  return s;
}
}

#endif
