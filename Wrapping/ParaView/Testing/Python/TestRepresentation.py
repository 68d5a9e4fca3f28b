"""Shows a small CSG scene in a render view through the plugin's CSG Tree Representation (the GPU
ray tracer) and checks its pixels against the CPU reference tracer (CSG Reference Render) at the
same camera: coverage, and a polygonal sphere composited per pixel by depth.

    pvbatch TestRepresentation.py PLUGIN RESULTS.json [REFERENCE.json] [--select]

Serially the images are checked against the CPU reference and written to RESULTS.json; with
REFERENCE.json (a serial run's), on several ranks, the composited images must match the serial
ones (the reference filter runs serially only: the tree is on rank 0, other ranks have none).
--select checks surface cell selection instead: the cell id selected at a pixel must be the
primitive id that the reference finds there."""
import json
import math
import os
import sys

import numpy
from paraview import servermanager, simple
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCollection

arguments = [a for a in sys.argv[1:] if a != "--select"]
select = "--select" in sys.argv
plugin, results_path = arguments[0], arguments[1]
reference_path = arguments[2] if len(arguments) > 2 else None
simple.LoadPlugin(plugin, remote=False)
failures = []

WIDTH, HEIGHT = 160, 120
BACKGROUND = [0.2, 0.3, 0.4]
# A box with a spherical bite out of one corner, a bar through it along x and a ball on top:
# primitive ids 0 (box), 1 (bite), 2 (bar), 3 (ball).
SCENE = """{"format": "vtkcsg-scene", "version": 1, "primitives": [
  {"type": "box", "min": [-1, -1, -1], "max": [1, 1, 1]},
  {"type": "sphere", "center": [1, 1, 1], "radius": 0.9},
  {"type": "cylinder", "p0": [-1.6, 0, 0], "p1": [1.6, 0, 0], "radius": 0.4},
  {"type": "sphere", "center": [0, 1.2, 0], "radius": 0.5}],
 "nodes": [{"prim": 0}, {"prim": 1}, {"op": "difference", "children": [0, 1]}, {"prim": 2},
           {"op": "union", "children": [2, 3]}, {"prim": 3}, {"op": "union", "children": [4, 5]}],
 "root": 6}
"""
# The polygonal ball pokes out of the box's front face: in front of the tree there, behind it
# elsewhere.
BALL_CENTER, BALL_RADIUS = numpy.array([-0.6, -0.4, 0.75]), 0.6
SCENE_SIZE = 4.6  # the diagonal of the tree's bounds

scene_path = os.path.join(os.path.dirname(os.path.abspath(results_path)), "representation.csg.json")
with open(scene_path, "w") as f:
    f.write(SCENE)
reader = simple.OpenDataFile(scene_path)

view = simple.CreateRenderView(ViewSize=[WIDTH, HEIGHT], OrientationAxesVisibility=0,
                               UseColorPaletteForBackground=0, Background=BACKGROUND,
                               UseFXAA=0)  # no edge smoothing: pixels are ray hits or not
display = simple.Show(reader, view)
if display.GetXMLName() != "CSGTreeRepresentation":
    failures.append(f"a vtkCSGTree is shown as {display.GetXMLName()}, not CSGTreeRepresentation")
simple.Render(view)  # the first render resets the camera: set it after
view.CameraPosition = [3, 2.4, 6]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.ResetCamera()  # frames the tree's bounds, which the representation reports
# The reset frames the bounds' sphere: come closer.
view.CameraPosition = [f + (p - f) / 1.5 for p, f in zip(view.CameraPosition, view.CameraFocalPoint)]
simple.Render(view)
camera = view.GetActiveCamera()
position = numpy.array(camera.GetPosition())
focal_point = numpy.array(camera.GetFocalPoint())
view_up = numpy.array(camera.GetViewUp())
view_angle = camera.GetViewAngle()
# The reset camera must look at the centre of the tree's bounds: x in [-1.6, 1.6] (the bar),
# y in [-1, 1.7] (box, ball), z in [-1, 1].
if numpy.abs(focal_point - [0, 0.35, 0]).max() > 1e-6:
    failures.append(f"the camera reset frames {focal_point}, not the tree's bounds")


def capture():
    """The view's RGB pixels, row 0 at the bottom, as a HEIGHT x WIDTH x 3 array."""
    image = view.SMProxy.CaptureWindow(1)
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    image.UnRegister(None)
    return pixels[:, :3].reshape(HEIGHT, WIDTH, 3).astype(int)


def covered(pixels):
    return numpy.abs(pixels - numpy.round(255 * numpy.array(BACKGROUND))).max(axis=2) > 2


def agreement(a, b):
    return float((a == b).mean())


def reference_image():
    """PrimitiveId and Depth of the CPU tracer at the view's camera and size."""
    render = simple.CSGReferenceRender(Input=reader, Width=WIDTH, Height=HEIGHT,
                                       Position=list(position), FocalPoint=list(focal_point),
                                       ViewUp=list(view_up), ViewAngle=view_angle, ResetCamera=0)
    image = servermanager.Fetch(render)
    ids = vtk_to_numpy(image.GetPointData().GetArray("PrimitiveId")).reshape(HEIGHT, WIDTH)
    depth = vtk_to_numpy(image.GetPointData().GetArray("Depth")).reshape(HEIGHT, WIDTH)
    simple.Delete(render)
    return ids, depth


def pixel_rays():
    """Unit ray directions through the pixel centres, as vtkCSGReferenceRenderer casts them."""
    normal = (position - focal_point) / numpy.linalg.norm(position - focal_point)
    sideways = numpy.cross(view_up, normal)
    sideways /= numpy.linalg.norm(sideways)
    up = numpy.cross(normal, sideways)
    tan_half = math.tan(math.radians(view_angle) / 2)
    u = ((numpy.arange(WIDTH) + 0.5) / WIDTH * 2 - 1) * tan_half * WIDTH / HEIGHT
    v = ((numpy.arange(HEIGHT) + 0.5) / HEIGHT * 2 - 1) * tan_half
    rays = -normal + u[None, :, None] * sideways + v[:, None, None] * up
    return rays / numpy.linalg.norm(rays, axis=2)[:, :, None]


def ball_hits(rays):
    """Distance to the ball along each ray (inf on a miss) and the pixels too close to call:
    near its silhouette, where the polygonal ball differs from the true one."""
    offset = position - BALL_CENTER
    b = rays @ offset
    discriminant = b * b - (offset @ offset - BALL_RADIUS**2)
    distance = numpy.where(discriminant > 0, -b - numpy.sqrt(numpy.maximum(discriminant, 0)), numpy.inf)
    closest = numpy.sqrt(numpy.maximum(offset @ offset - b * b, 0))  # of the ray to the centre
    return distance, numpy.abs(closest - BALL_RADIUS) < 0.03 * BALL_RADIUS


def check_selection(ids):
    """Selecting the cell at a pixel inside each visible primitive gives that primitive's id."""
    checked = 0
    for primitive in sorted(set(ids[ids >= 0].tolist())):
        inside = ids == primitive
        # Pixels whose 5 x 5 neighbourhood is the same primitive: no edge is near.
        core = numpy.zeros_like(inside)
        core[2:-2, 2:-2] = numpy.logical_and.reduce(
            [inside[2 + dy:HEIGHT - 2 + dy, 2 + dx:WIDTH - 2 + dx]
             for dy in range(-2, 3) for dx in range(-2, 3)])
        rows, columns = numpy.nonzero(core)
        if len(rows) == 0:
            continue
        y, x = int(rows[len(rows) // 2]), int(columns[len(rows) // 2])
        representations, sources = vtkCollection(), vtkCollection()
        view.SMProxy.SelectSurfaceCells([x, y, x, y], representations, sources, False)
        selected = []
        for i in range(sources.GetNumberOfItems()):
            source = servermanager._getPyProxy(sources.GetItemAsObject(i))
            if representations.GetItemAsObject(i) == display.SMProxy:
                selected += list(source.IDs)[1::2]  # (process, cell id) pairs
        if selected != [primitive]:
            failures.append(f"pixel ({x}, {y}) selects cells {selected}, not primitive {primitive}")
        checked += 1
    if checked < 3:
        failures.append(f"only {checked} primitives were large enough to select")
    # Background pixels select nothing.
    y, x = numpy.argwhere(ids < 0)[0]
    representations, sources = vtkCollection(), vtkCollection()
    view.SMProxy.SelectSurfaceCells([int(x), int(y), int(x), int(y)], representations, sources, False)
    if representations.GetNumberOfItems():
        failures.append(f"background pixel ({x}, {y}) selects something")


tree_only = capture()
if select:
    ids, _ = reference_image()
    check_selection(ids)
else:
    ball = simple.Sphere(Center=list(BALL_CENTER), Radius=BALL_RADIUS, ThetaResolution=96,
                         PhiResolution=96)
    ball_display = simple.Show(ball, view)
    ball_display.AmbientColor = ball_display.DiffuseColor = [1, 0, 0]
    ball_display.Ambient, ball_display.Diffuse, ball_display.Specular = 1, 0, 0
    simple.Render(view)
    with_ball = capture()
    red = (with_ball[:, :, 0] > 200) & (with_ball[:, :, 1] < 30) & (with_ball[:, :, 2] < 30)
    coverage = covered(tree_only)
    results = {"coverage": "".join("1" if c else "0" for c in coverage.ravel()),
               "ball": "".join("1" if c else "0" for c in red.ravel())}
    if reference_path:
        with open(reference_path) as f:
            reference = json.load(f)
        for name, mask in results.items():
            match = agreement(numpy.array(list(mask)), numpy.array(list(reference[name])))
            if match < 0.999:
                failures.append(f"{name}: {match:.4f} of the pixels as serially")
    else:
        ids, depth = reference_image()
        match = agreement(coverage, ids >= 0)
        print(f"coverage: {coverage.sum()} pixels, {match:.4f} as the reference")
        if match < 0.99 or coverage.sum() < 0.2 * WIDTH * HEIGHT:
            failures.append(f"coverage: {coverage.sum()} pixels, {match:.4f} as the reference")
        # The ball is in front where the ray meets it before the tree; pixels where the two are
        # within 1 % of the scene's size, or near the ball's silhouette, are too close to call.
        distance, silhouette = ball_hits(pixel_rays())
        with numpy.errstate(invalid="ignore"):  # inf - inf where both miss
            near = numpy.isfinite(distance) & (numpy.abs(distance - depth) < 0.01 * SCENE_SIZE)
        decided = ~silhouette & ~near
        in_front = decided & (distance < depth)
        behind = decided & numpy.isfinite(distance) & (distance > depth)
        match = agreement(red[decided], in_front[decided])
        print(f"ball: {in_front.sum()} pixels in front of the tree, {behind.sum()} behind, "
              f"{match:.4f} as the reference")
        if match < 0.99 or in_front.sum() < 200 or behind.sum() < 200:
            failures.append(f"ball: {in_front.sum()} pixels in front, {behind.sum()} behind, "
                            f"{match:.4f} as the reference")
        with open(results_path, "w") as f:
            json.dump(results, f)

print("\n".join(failures) or "ok")
# Only on failure: under MPI, a script that calls sys.exit skips pvbatch's MPI finalize.
if failures:
    sys.exit(1)
