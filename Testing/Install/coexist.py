"""Both vtkcsg packages in one interpreter: Debian's python3 in a venv holding the pip wheel,
with the CMake build's VTK-wrapped package on sys.path before or after it. They must act as one
package with both APIs, whose booleans of the same spheres agree.
    python coexist.py <build>/lib/python3/dist-packages first|last"""
import sys
from collections import Counter

packages, order = sys.argv[1], sys.argv[2]
if order == "first":
    sys.path.insert(0, packages)
else:
    sys.path.append(packages)

import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkMassProperties  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402

import vtkcsg  # noqa: E402

imported_from_build = vtkcsg.__file__.startswith(packages)
assert imported_from_build == (order == "first"), (order, vtkcsg.__file__)
assert "boolean" in vtkcsg.__all__ and "vtkNaryBooleanPolyDataFilter" in vtkcsg.__all__

spheres = []
for centre, radius in (((0, 0, 0), 1.0), ((0.9, 0.2, 0.1), 0.7)):
    source = vtkSphereSource()
    source.SetCenter(*centre)
    source.SetRadius(radius)
    source.SetThetaResolution(40)
    source.SetPhiResolution(30)
    source.Update()
    spheres.append(source)

# The VTK filter of the CMake build.
nary = vtkcsg.vtkNaryBooleanPolyDataFilter()
for source in spheres:
    nary.AddInputConnection(source.GetOutputPort())
nary.SetExpression("0 - 1")
mass = vtkMassProperties()
mass.SetInputConnection(nary.GetOutputPort())
mass.Update()
vtk_volume = mass.GetVolume()

# The pip package's numpy call on the same triangles.
meshes = []
for source in spheres:
    polydata = source.GetOutput()
    points = vtk_to_numpy(polydata.GetPoints().GetData()).astype(np.float64)
    faces = vtk_to_numpy(polydata.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    meshes.append((points, faces))
V, F = vtkcsg.boolean(meshes, "0 - 1")
a, b, c = (V[F[:, k]] for k in range(3))
numpy_volume = float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)
edges = Counter(map(tuple, np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])))
assert all(edges[(q, p)] == n for (p, q), n in edges.items()), "open numpy result"

assert vtk_volume > 0 and abs(vtk_volume - numpy_volume) < 1e-9 * vtk_volume, (vtk_volume,
                                                                               numpy_volume)
print(f"build's package {order}: vtkcsg from {vtkcsg.__file__}; "
      f"VTK filter {nary.GetOutput().GetNumberOfCells()} cells, volume {vtk_volume:.12f}; "
      f"numpy call {len(F)} triangles, volume {numpy_volume:.12f}")
