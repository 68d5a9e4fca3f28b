"""The GPU ray tracer from Python, in a small off-screen window under Xvfb: a paper scene
drawn by a vtkCSGActor through vtkCSGRenderPass next to a polygonal sphere. Its id buffer
must match the CPU reference tracer at the same camera, the sphere must hide the tree where
it is in front, and vtkHardwareSelector must return the tree's primitive ids as cell ids."""
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkSelectionNode
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkHardwareSelector, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL overrides)

from vtkcsg import (vtkCSGActor, vtkCSGIdBuffer, vtkCSGReferenceRenderer, vtkCSGRenderPass,
                    vtkCSGTreeOptimizer, vtkCSGTreeSource)

WIDTH, HEIGHT = 120, 90
source = vtkCSGTreeSource()
source.SetSceneToCheese()
source.SetSize(40)
optimizer = vtkCSGTreeOptimizer()
optimizer.SetInputConnection(source.GetOutputPort())
optimizer.Update()
tree = optimizer.GetOutput()
bounds = numpy.array(tree.GetBounds())
diagonal = numpy.linalg.norm(bounds[1::2] - bounds[::2])

reference = vtkCSGReferenceRenderer()  # ResetCamera from direction (2, 1.5, 3), as below
reference.SetInputData(tree)
reference.SetWidth(WIDTH)
reference.SetHeight(HEIGHT)
reference.SetPosition(2, 1.5, 3)
reference.Update()
expected = vtk_to_numpy(reference.GetOutput().GetPointData().GetArray("PrimitiveId"))

window = vtkRenderWindow()
window.SetOffScreenRendering(True)
window.SetSize(WIDTH, HEIGHT)
window.SetMultiSamples(0)
renderer = vtkRenderer()
window.AddRenderer(renderer)
csg = vtkCSGActor()
csg.SetTree(tree)
renderer.AddActor(csg)
renderer.SetPass(vtkCSGRenderPass())
camera = renderer.GetActiveCamera()
camera.SetPosition(2, 1.5, 3)
camera.SetFocalPoint(0, 0, 0)
renderer.ResetCamera()
window.Render()

failures = []
ids = vtkCSGIdBuffer()
if not ids.Capture(renderer):
    failures.append("id buffer capture failed")
got = vtk_to_numpy(ids.GetIdBuffer().GetPointData().GetArray("PrimitiveId"))
agreement = (got == expected).mean()
if agreement < 0.995 or (expected >= 0).mean() < 0.2:
    failures.append(f"PrimitiveId agrees with the CPU reference on {agreement:.4f} of pixels")



def select(x0, y0, x1, y1):
    """{prop: set of cell ids} that vtkHardwareSelector finds in the pixel rectangle."""
    selector = vtkHardwareSelector()
    selector.SetRenderer(renderer)
    selector.SetArea(x0, y0, x1, y1)
    selector.SetFieldAssociation(vtkDataObject.FIELD_ASSOCIATION_CELLS)
    selection = selector.Select()
    found = {}
    for n in range(selection.GetNumberOfNodes()):
        node = selection.GetNode(n)
        prop = node.GetProperties().Get(vtkSelectionNode.PROP())
        found.setdefault(prop, set()).update(vtk_to_numpy(node.GetSelectionList()).tolist())
    return found


visible = set(numpy.unique(expected[expected >= 0]).tolist())
whole = select(0, 0, WIDTH - 1, HEIGHT - 1)
if set(whole) != {csg} or whole[csg] != visible:
    failures.append(f"selecting the whole window gives {len(whole.get(csg, ()))} primitives "
                    f"of {len(visible)} visible ones")
pixels = [(x, y) for y in range(9, HEIGHT, 24) for x in range(7, WIDTH, 29)]
wrong = 0
for x, y in pixels:
    found = select(x, y, x, y)
    want = expected[x + y * WIDTH]
    wrong += found != ({csg: {want}} if want >= 0 else {})
if wrong:
    failures.append(f"hardware selection differs from the reference at {wrong} of {len(pixels)} pixels")

# A sphere in front of the tree's centre hides it there; depth compositing per pixel.
ball = vtkSphereSource()
ball.SetCenter(camera.GetFocalPoint())
ball.SetRadius(0.15 * diagonal)
ball_mapper = vtkPolyDataMapper()
ball_mapper.SetInputConnection(ball.GetOutputPort())
ball_actor = vtkActor()
ball_actor.SetMapper(ball_mapper)
ball_actor.SetPosition(*(-0.45 * diagonal * numpy.array(camera.GetDirectionOfProjection())))
renderer.AddActor(ball_actor)
window.Render()
if set(select(WIDTH // 2, HEIGHT // 2, WIDTH // 2, HEIGHT // 2)) != {ball_actor}:
    failures.append("the sphere in front does not hide the tree at the centre")

print("\n".join(failures) or f"ok: {agreement:.4f} of pixels agree, {len(pixels)} pixels selected")
sys.exit(1 if failures else 0)
