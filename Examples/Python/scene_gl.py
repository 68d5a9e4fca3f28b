"""A CSG scene ray traced on the GPU per fragment, next to an ordinary VTK actor: an
interactive window, or with an output name a PNG drawn off screen.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Examples/Python/scene_gl.py [SCENE.csg.json | MODEL.csg] [cheese_gl.png]
"""
import sys

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkRenderWindowInteractor,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkInteractionStyle  # noqa: F401 (trackball camera)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL overrides)

from vtkcsg import vtkCSGActor, vtkCSGRenderPass, vtkCSGTreeOptimizer, vtkCSGTreeReader, vtkCSGTreeSource

scenes = [a for a in sys.argv[1:] if not a.endswith(".png")]
images = [a for a in sys.argv[1:] if a.endswith(".png")]
if scenes:
    source = vtkCSGTreeReader()
    source.SetFileName(scenes[0])
else:
    source = vtkCSGTreeSource()  # the paper's Cheese: a box with 200 spherical holes
    source.SetSceneToCheese()
    source.SetSize(200)
optimizer = vtkCSGTreeOptimizer()  # positive form, SAH treelets, minimal height
optimizer.SetInputConnection(source.GetOutputPort())
optimizer.Update()

csg = vtkCSGActor()
csg.SetTree(optimizer.GetOutput())
# csg.GetCSGMapper().ShadowsOn() would add hard shadows from the renderer's lights.
ball = vtkSphereSource()  # a polygonal actor: the two occlude each other per pixel
ball.SetThetaResolution(48)
ball.SetPhiResolution(24)
ball.SetRadius(0.3)
ball_mapper = vtkPolyDataMapper()
ball_mapper.SetInputConnection(ball.GetOutputPort())
ball_actor = vtkActor()
ball_actor.SetMapper(ball_mapper)
ball_actor.SetPosition(0.4, 0.4, 0.4)
ball_actor.GetProperty().SetColor(0.9, 0.3, 0.2)

renderer = vtkRenderer()
renderer.AddActor(csg)
renderer.AddActor(ball_actor)
renderer.SetPass(vtkCSGRenderPass())  # keeps hardware selection working
renderer.SetBackground(0.15, 0.18, 0.22)
renderer.GetActiveCamera().SetPosition(2, 1.5, 3)
renderer.ResetCamera()
window = vtkRenderWindow()
window.AddRenderer(renderer)
window.SetSize(640, 480)

if images:
    window.SetOffScreenRendering(True)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(images[0])
    writer.Write()
    print(f"{images[0]}: {optimizer.GetOutput().GetNumberOfPrimitives()} primitives")
else:
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.Initialize()
    window.Render()
    interactor.Start()
