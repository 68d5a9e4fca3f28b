"""OpenSCAD programs through vtkCSGTreeReader: a .scad is evaluated by the installed openscad
into its CSG tree, which meshes to the volume and bounds of OpenSCAD's own STL (float32: 1e-4
relative in volume) -- text() among them; a syntax
error, an unsupported construct and a missing openscad are one clear error each and an empty
tree. Skips (exit 125) without openscad.
    python3 TestReadSCAD.py [shared-data folder]"""
import shutil
import subprocess
import sys
from pathlib import Path

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersCore import vtkMassProperties, vtkTriangleFilter
from vtkmodules.vtkIOGeometry import vtkSTLReader

from vtkcsg import vtkCSGTreeReader, vtkCSGTreeToPolyData

if not shutil.which("openscad"):
    print("SKIPPED: openscad is not installed")
    sys.exit(125)

failures = []
Path("drilled.scad").write_text(
    "difference() {\n  cube(2, center = true);\n  sphere(r = 1.2, $fn = 24);\n"
    "  rotate([90, 0, 0]) cylinder(h = 3, r = 0.3, center = true, $fn = 12);\n}\n")
# A twisted, scaled extrusion of a shape with a hole away from the axis (OpenSCAD's slices and
# wall diagonals decide its volume) and a partial turn.
Path("twisted.scad").write_text(
    "linear_extrude(height = 30, twist = 140, scale = 0.7) translate([3, 0])\n"
    "  difference() { square(10); translate([5, 4]) circle(r = 2, $fn = 12); }\n"
    "translate([40, 0, 0]) rotate_extrude(angle = 250, $fn = 30) translate([5, 0]) circle(r = 2);\n")
Path("syntax.scad").write_text("cube(2\n")
Path("surface.scad").write_text("surface(file = \"heights.dat\");\n")
# text() laid out as OpenSCAD does: kerned pairs, UTF-8, alignments, spacing, curve pieces from
# $fn, a named bold serif font, a vertical run, and text cut by a box it overhangs (so that the
# glyphs' places decide the volume, not only their areas).
texts = {
    "kerning.scad": 'linear_extrude(2) text("AVWAY Typo", size = 12);',
    "aligned.scad": 'linear_extrude(1) text("Grüße & 30%", size = 7, halign = "center", '
                    'valign = "center", spacing = 1.3, $fn = 40);',
    "vertical.scad": 'linear_extrude(1) text("ab", font = "DejaVu Serif:style=Bold", '
                     'direction = "ttb", halign = "right", valign = "top");',
    "engraved.scad": 'difference() { cube([40, 14, 3]);\n'
                     '  translate([2, 2, 2]) linear_extrude(2) text("Engraved", size = 9); }',
}
for name, source in texts.items():
    Path(name).write_text(source + "\n")
models = [Path("drilled.scad"), Path("twisted.scad")] + [Path(name) for name in texts]
# CSG.scad, and example016.scad, which imports example016.stl from its own folder, not from the
# working directory.
for shared in ("Basics/CSG.scad", "Old/example016.scad"):
    path = Path(sys.argv[1]) / "scad/openscad-examples" / shared if len(sys.argv) > 1 else None
    if path and path.is_file():
        models.append(path)


def errors_of(algorithm):
    """The messages of the algorithm's vtkErrorMacro, as they come."""
    messages = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        messages.append(message)

    algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
    return messages


def volume(port):
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(port)
    mass = vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    return mass.GetVolume()


for model in models:
    reader = vtkCSGTreeReader()
    reader.SetFileName(str(model))
    errors = errors_of(reader)
    mesher = vtkCSGTreeToPolyData()
    mesher.SetInputConnection(reader.GetOutputPort())
    ours = volume(mesher.GetOutputPort())
    stl = Path(model.stem + "-openscad.stl")
    subprocess.run(["openscad", "-o", str(stl), str(model)], check=True, capture_output=True)
    stl_reader = vtkSTLReader()
    stl_reader.SetFileName(str(stl))
    theirs = volume(stl_reader.GetOutputPort())
    print(f"{model.name}: vtkcsg {ours:.8f}, openscad {theirs:.8f}")
    if errors or not abs(ours - theirs) < 1e-4 * theirs:
        failures.append(f"{model.name}: volume {ours} against OpenSCAD's {theirs} {errors}")
    # The same place: bounds within 1e-5 of the largest coordinate (float32, and curves cut
    # into pieces at places that OpenSCAD's float arithmetic moves slightly).
    ours_box, theirs_box = mesher.GetOutput().GetBounds(), stl_reader.GetOutput().GetBounds()
    reach = max(abs(b) for b in theirs_box)
    if any(abs(a - b) > 1e-5 * reach for a, b in zip(ours_box, theirs_box)):
        failures.append(f"{model.name}: bounds {ours_box} against OpenSCAD's {theirs_box}")

for name, executable, expected in (
        ("syntax.scad", "openscad", "Parser error"),
        ("surface.scad", "openscad", "unsupported construct 'surface'"),
        ("drilled.scad", "no-such-openscad", "'no-such-openscad' not found")):
    reader = vtkCSGTreeReader()
    reader.SetFileName(name)
    reader.SetOpenSCADExecutable(executable)
    errors = errors_of(reader)
    reader.Update()
    primitives = reader.GetOutput().GetNumberOfPrimitives()
    print(f"{name} with {executable}: {errors}")
    if len(errors) != 1 or expected not in errors[0] or \
            name not in errors[0] or primitives != 0:
        failures.append(f"{name}: expected one error with '{expected}', got {errors}, "
                        f"{primitives} primitives")

for failure in failures:
    print("FAILED:", failure)
sys.exit(1 if failures else 0)
