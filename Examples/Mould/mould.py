"""A two-part mould around a scanned object: the scan's points and normals become a closed
solid (vtkCSGSurfaceReconstruction: PCL Poisson, cleaned by CGAL), and a block minus that
solid, cut in two at a parting plane, comes from the exact n-ary boolean. Writes the halves
as STL and a picture of the mould opened:

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Mould/mould.py \\
        ../shared/data/meshes/common-3d-test-models/stanford-bunny.obj bunny

Exits 1 unless the halves and the solid fill the block.
"""
import sys

from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkMassProperties, vtkPolyDataNormals
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLWriter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm

from vtkcsg import vtkCSGSurfaceReconstruction, vtkNaryBooleanPolyDataFilter

if len(sys.argv) != 3:
    sys.exit(f"usage: {sys.argv[0]} SCAN.obj PREFIX")
scan_file, prefix = sys.argv[1:]


def volume(source):
    mass = vtkMassProperties()
    mass.SetInputConnection(source.GetOutputPort())
    mass.Update()
    return mass.GetVolume()


# The Stanford bunny's scan is open, which the exact boolean refuses: its vertices and the
# normals of its triangles are the oriented scan.
scan = vtkOBJReader()
scan.SetFileName(scan_file)
normals = vtkPolyDataNormals()
normals.SetInputConnection(scan.GetOutputPort())
normals.SplittingOff()
normals.ComputeCellNormalsOff()
solid = vtkCSGSurfaceReconstruction()
solid.SetInputConnection(normals.GetOutputPort())
solid.SetDepth(8)
solid.Update()
if solid.GetOutput().GetNumberOfPolys() == 0:
    sys.exit(1)  # vtkCSGSurfaceReconstruction has said why

# The block: the solid's box with a margin; the parting plane through its middle in y.
b = solid.GetOutput().GetBounds()
margin = 0.15 * max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
middle = 0.5 * (b[2] + b[3])


def box(*bounds):
    """A closed box: vtkCubeSource gives each face its own corners, which cleaning merges."""
    faces = vtkCubeSource()
    faces.SetBounds(*bounds)
    faces.SetOutputPointsPrecision(vtkAlgorithm.DOUBLE_PRECISION)
    cleaned = vtkCleanPolyData()
    cleaned.SetInputConnection(faces.GetOutputPort())
    return cleaned


block = box(b[0] - margin, b[1] + margin, b[2] - margin, b[3] + margin,
            b[4] - margin, b[5] + margin)
below = box(b[0] - 2 * margin, b[1] + 2 * margin, b[2] - 2 * margin, middle,
            b[4] - 2 * margin, b[5] + 2 * margin)  # everything under the parting plane

# Inputs: 0 the block, 1 the solid, 2 below the parting plane.
halves = {}
for name, expression in (("lower", "(0 & 2) - 1"), ("upper", "0 - 1 - 2")):
    half = vtkNaryBooleanPolyDataFilter()
    half.SetExpression(expression)
    for source in (block, solid, below):
        half.AddInputConnection(source.GetOutputPort())
    half.Update()
    if half.GetOutput().GetNumberOfPolys() == 0:
        sys.exit(1)  # the boolean has said why
    halves[name] = half

block_volume = (b[1] - b[0] + 2 * margin) * (b[3] - b[2] + 2 * margin) * (b[5] - b[4] + 2 * margin)
parts = volume(halves["lower"]) + volume(halves["upper"]) + volume(solid)
gap = abs(parts - block_volume) / block_volume
print(f"solid: {solid.GetOutput().GetNumberOfPolys()} triangles, volume {volume(solid):.6g}; "
      f"halves {volume(halves['lower']):.6g} + {volume(halves['upper']):.6g} of the block's "
      f"{block_volume:.6g} (relative gap {gap:.2g})")
for name, source in (("solid", solid), *halves.items()):
    writer = vtkSTLWriter()
    writer.SetInputConnection(source.GetOutputPort())
    writer.SetFileName(f"{prefix}-{name}.stl")
    writer.Write()

# The mould opened: the upper half turned over beside the lower, both cavities in view.
centre = (0.5 * (b[0] + b[1]), middle, 0.5 * (b[4] + b[5]))
renderer = vtkRenderer()
renderer.SetBackground(1, 1, 1)
for half, turn, shift in ((halves["lower"], 0, 0),
                          (halves["upper"], 180, (b[1] - b[0]) + 3 * margin)):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(half.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.SetOrigin(centre)
    actor.RotateZ(turn)
    actor.AddPosition(shift, 0, 0)
    actor.GetProperty().SetColor(0.85, 0.62, 0.42)
    renderer.AddActor(actor)
camera = renderer.GetActiveCamera()
camera.SetViewUp(0, 0, -1)
camera.SetFocalPoint(centre)
camera.SetPosition(centre[0], centre[1] + 1, centre[2] + 0.8)
renderer.ResetCamera()
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(480, 320)
window.AddRenderer(renderer)
window.Render()
image = vtkWindowToImageFilter()
image.SetInput(window)
png = vtkPNGWriter()
png.SetInputConnection(image.GetOutputPort())
png.SetFileName(f"{prefix}.png")
png.Write()
# The exact boolean's pieces (closed: it checks every result) fill the block to the rounding
# of the inputs to its grid; a lost or doubled piece would not.
sys.exit(0 if gap < 1e-9 else 1)
