"""Loads the vtkCSG plugin into pvbatch and runs every proxy: booleans of two spheres against
the lens formula and inclusion-exclusion, scene files with known volumes, points cropped by a
scene, the paper scenes through the optimizer and CSG To Mesh, each mesh closed; every proxy in
the vtkCSG menu, the boolean's expression and the reference render's camera in property groups.

    pvbatch TestPlugin.py PLUGIN RESULTS.json [REFERENCE.json]

Results are global (data fetched from every rank), written to RESULTS.json; with REFERENCE.json
(a serial run's) they must match it, so that N ranks give what one gives."""
import json
import math
import os
import sys

from paraview import servermanager, simple
from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkMassProperties, vtkTriangleFilter

plugin, results_path = sys.argv[1], sys.argv[2]
reference_path = sys.argv[3] if len(sys.argv) > 3 else None
simple.LoadPlugin(plugin, remote=False)  # adds the plugin's proxies to paraview.simple
failures = []
results = {}


def measure(name, proxy):
    """Global volume and cell count of a proxy's polygonal output; checks it is closed."""
    proxy.UpdatePipeline()
    mesh = servermanager.Fetch(proxy)  # appends the pieces of all ranks
    cells = proxy.GetDataInformation().GetNumberOfCells()
    if cells == 0 or mesh.GetNumberOfCells() != cells:
        failures.append(f"{name}: {cells} cells, {mesh.GetNumberOfCells()} fetched")
    edges = vtkFeatureEdges()
    edges.SetInputData(mesh)
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    if edges.GetOutput().GetNumberOfCells():
        failures.append(f"{name}: {edges.GetOutput().GetNumberOfCells()} open or non-manifold edges")
    triangles = vtkTriangleFilter()  # CSG To Mesh keeps a lone primitive's polygons
    triangles.SetInputData(mesh)
    mass = vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    results[name] = {"cells": cells, "volume": mass.GetVolume()}
    return mass.GetVolume()


# Two balls of radius R whose centres are D apart, as in the VTK 9.1 build's Python test.
R, D, RESOLUTION = 1.0, 1.2, 96
balls = [simple.Sphere(Center=[x, 0, 0], Radius=R, ThetaResolution=RESOLUTION, PhiResolution=RESOLUTION)
         for x in (0, D)]
volumes = {}
for expression in ("0 & 1", "0 | 1", "0 - 1"):
    volumes[expression] = measure(expression, simple.NaryBoolean(Input=balls, Expression=expression))
ball = measure("ball 0", simple.NaryBoolean(Input=balls[:1], Expression="0"))
other = measure("ball 1", simple.NaryBoolean(Input=balls[1:], Expression="0"))
lens = math.pi * (4 * R + D) * (2 * R - D) ** 2 / 12
# The polyhedra are inscribed: the lens misses the balls' missing volume per area over its area.
missing_per_area = (4 / 3 * math.pi * R**3 - ball) / (4 * math.pi * R**2)
lens_area = 2 * 2 * math.pi * R * (R - D / 2)
if abs(volumes["0 & 1"] - (lens - missing_per_area * lens_area)) > 0.5 * missing_per_area * lens_area:
    failures.append(f"lens volume {volumes['0 & 1']} vs {lens}")
if abs(volumes["0 & 1"] + volumes["0 | 1"] - ball - other) > 1e-6:
    failures.append("inclusion-exclusion does not hold")
if abs(volumes["0 - 1"] - (ball - volumes["0 & 1"])) > 1e-6:
    failures.append("the difference does not add up")

# The volumetric boolean on the same balls: the exact union's volume within 2 %.
level_sets = measure("0 | 1 volumetric",
                     simple.NaryBoolean(Input=balls, Expression="0 | 1", Volumetric=1))
if abs(level_sets - volumes["0 | 1"]) > 0.02 * volumes["0 | 1"]:
    failures.append(f"volumetric union {level_sets} vs exact {volumes['0 | 1']}")

# Scene files through the reader factory: a box minus a bar through it (8 - 2) and an OpenSCAD
# cylinder with $fn = 6 (a hexagonal prism).
directory = os.path.dirname(os.path.abspath(results_path))
scenes = {
    "bar.csg.json": ('{"format": "vtkcsg-scene", "version": 1, "primitives": ['
                     '{"type": "box", "min": [0, 0, 0], "max": [2, 2, 2]},'
                     '{"type": "box", "min": [0.5, 0.5, -0.5], "max": [1.5, 1.5, 2.5]}],'
                     '"nodes": [{"prim": 0}, {"prim": 1}, {"op": "difference", "children": [0, 1]}],'
                     '"root": 2}\n', 6.0),
    "prism.csg": ("cylinder($fn = 6, $fa = 12, $fs = 2, h = 1, r1 = 1, r2 = 1, center = false);\n",
                  3 * math.sqrt(3) / 2),
}
for name, (text, expected) in scenes.items():
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    reader = simple.OpenDataFile(path)
    if reader is None or reader.GetXMLName() != "CSGSceneReader":
        failures.append(f"{name}: not opened by the CSG scene reader")
        continue
    for optimized in (False, True):
        tree = simple.CSGTreeOptimizer(Input=reader) if optimized else reader
        volume = measure(f"{name}{' optimized' if optimized else ''}", simple.CSGToMesh(Input=tree))
        if abs(volume - expected) > 1e-9:
            failures.append(f"{name}: volume {volume}, not {expected}")

# CSG Crop Points: the points of a sphere's surface in the box minus the bar, counted
# independently from the solid's definition (every rank holds the whole tree).
bar = simple.OpenDataFile(os.path.join(directory, "bar.csg.json"))
surface = simple.Sphere(Center=[1, 1, 1], Radius=0.9, ThetaResolution=40, PhiResolution=40)
kept = simple.CSGCropPoints(Input=surface, Solid=bar)
kept.UpdatePipeline()
points, cloud = servermanager.Fetch(kept), servermanager.Fetch(surface)


def in_bar_solid(p):
    return all(0 < c < 2 for c in p) and not (0.5 < p[0] < 1.5 and 0.5 < p[1] < 1.5)


expected = sum(in_bar_solid(cloud.GetPoint(i)) for i in range(cloud.GetNumberOfPoints()))
if points.GetNumberOfPoints() != expected or expected == 0:
    failures.append(f"CSG Crop Points: {points.GetNumberOfPoints()} points kept, {expected} inside")

# The paper scenes, small: the optimizer must not change the solid.
paper_volumes = {}
for scene, size in (("City", 40), ("Cheese", 30), ("Satellites", 4)):
    source = simple.CSGPaperScene(Scene=scene, Size=size)
    plain = paper_volumes[scene] = measure(scene, simple.CSGToMesh(Input=source))
    optimized = measure(f"{scene} optimized",
                        simple.CSGToMesh(Input=simple.CSGTreeOptimizer(Input=source)))
    if abs(plain - optimized) > 1e-6 * plain:
        failures.append(f"{scene}: optimized volume {optimized} vs {plain}")

# Seed (default 1): the same seed gives the same city, another seed another one.
for seed in (1, 2):
    volume = measure(f"City seed {seed}",
                     simple.CSGToMesh(Input=simple.CSGPaperScene(Scene="City", Size=40, Seed=seed)))
    if (volume == paper_volumes["City"]) != (seed == 1):
        failures.append(f"City of seed {seed}: volume {volume}, default seed's {paper_volumes['City']}")

# Every proxy under a vtkCSG menu; the boolean's expression and the reference render's camera in
# property groups of their own.
prototypes = servermanager.ProxyManager().SMProxyManager
for group, name in (("sources", "CSGSceneReader"), ("sources", "CSGPaperScene"),
                    ("filters", "NaryBoolean"), ("filters", "CSGTreeOptimizer"), ("filters", "CSGToMesh"),
                    ("filters", "CSGPointClassifier"), ("filters", "CSGReferenceRender")):
    hints = prototypes.GetPrototypeProxy(group, name).GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    if menu is None or menu.GetAttribute("category") != "vtkCSG":
        failures.append(f"{name}: not in the vtkCSG menu")


def property_groups(group, name):
    proxy = prototypes.GetPrototypeProxy(group, name)
    groups = {}
    for i in range(proxy.GetNumberOfPropertyGroups()):
        members = proxy.GetPropertyGroup(i)
        groups[members.GetXMLLabel()] = [proxy.GetPropertyName(members.GetProperty(k))
                                         for k in range(members.GetNumberOfProperties())]
    return groups


for group, name, label, members in (
        ("filters", "NaryBoolean", "Expression", ["Expression"]),
        ("filters", "CSGReferenceRender", "Camera",
         ["Position", "FocalPoint", "ViewUp", "ViewAngle", "ResetCamera"])):
    got = property_groups(group, name).get(label)
    if got != members:
        failures.append(f"{name}: group {label} holds {got}, not {members}")

with open(results_path, "w") as f:
    json.dump(results, f, indent=1, sort_keys=True)
if reference_path:
    with open(reference_path) as f:
        reference = json.load(f)
    for name, expected in reference.items():
        got = results.get(name)
        if got is None or got["cells"] != expected["cells"] or \
                abs(got["volume"] - expected["volume"]) > 1e-9 * max(1.0, expected["volume"]):
            failures.append(f"{name}: {got} on "
                            f"{servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()}"
                            f" ranks, {expected} serially")

print("\n".join(failures) or "ok")
# Only on failure: under MPI, a script that calls sys.exit skips pvbatch's MPI finalize.
if failures:
    sys.exit(1)
