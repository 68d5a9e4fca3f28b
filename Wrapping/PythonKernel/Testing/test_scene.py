"""vtkcsg.Scene through pip's install: scene files and paper scenes meshed exactly (volumes of
boxes exact, closed), the optimizer keeping the solid, point membership against the boxes'
own inequalities, and the errors of bad files."""
import shutil
import subprocess

import numpy as np
import pytest

import vtkcsg
from test_boolean import closed, volume

BOXES = """{"format": "vtkcsg-scene", "version": 1,
 "primitives": [{"type": "box", "min": [0, 0, 0], "max": [2, 2, 2]},
  {"type": "box", "min": [1, 1, 1], "max": [3, 3, 3]},
  {"type": "box", "min": [-1, 0.5, 0.5], "max": [0.5, 1.5, 1.5]}],
 "nodes": [{"prim": 0}, {"prim": 1}, {"op": "difference", "children": [0, 1]}, {"prim": 2},
  {"op": "union", "children": [2, 3]}],
 "root": 4}"""
# (2^3 - 1) plus the third box's part outside the first: 1.5 x 1 x 1 minus 0.5 x 1 x 1.
BOXES_VOLUME = 7 + 1.0


@pytest.fixture
def boxes(tmp_path):
    path = tmp_path / "boxes.csg.json"
    path.write_text(BOXES)
    return vtkcsg.read_scene(path)


def test_scene_file_mesh(boxes):
    assert boxes.primitives == 3
    V, F, info = boxes.mesh(return_info=True)
    assert closed(F)
    assert abs(volume(V, F) - BOXES_VOLUME) < 1e-12
    assert set(np.unique(info["primitive_id"])) == {0, 1, 2}


def test_optimizer_keeps_the_solid(boxes):
    optimized = boxes.optimize()
    assert optimized.optimizer_stats["nodes_after"] > 0
    assert abs(volume(*optimized.mesh()) - BOXES_VOLUME) < 1e-12


def test_contains_against_the_inequalities(boxes):
    rng = np.random.default_rng(5)
    points = rng.uniform(-1.5, 3.5, size=(20000, 3))

    def inside(lo, hi):
        return np.all((points > lo) & (points < hi), axis=1)

    want = (inside(0, 2) & ~inside(1, 3)) | inside(np.array([-1, 0.5, 0.5]), np.array([0.5, 1.5, 1.5]))
    got = boxes.contains(points)
    assert got.dtype == bool and np.array_equal(got, want)
    assert not boxes.contains(np.array([[np.nan, 1.0, 1.0]]))[0]


def test_openscad_file_and_paper_scenes(tmp_path):
    path = tmp_path / "difference.csg"
    path.write_text("difference() {\n  cube(size = [2, 2, 2], center = true);\n"
                    "  multmatrix([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, 0, 1]]) {\n"
                    "    sphere($fn = 16, $fa = 12, $fs = 2, r = 1.2);\n  }\n}\n")
    V, F = vtkcsg.read_scene(path).mesh()
    assert closed(F) and 0 < volume(V, F) < 8
    for name, size in (("city", 40), ("cheese", 20), ("satellites", 4)):
        scene = vtkcsg.paper_scene(name, size)
        V, F = scene.mesh()
        assert closed(F) and volume(V, F) > 0
        assert abs(volume(*scene.optimize().mesh()) - volume(V, F)) <= 1e-9 * volume(V, F)


def test_bad_files_raise(tmp_path):
    broken = tmp_path / "broken.csg.json"
    broken.write_text('{"format": "vtkcsg-scene", "version": 1, "primitives": [')
    with pytest.raises(ValueError):
        vtkcsg.read_scene(broken)
    with pytest.raises(ValueError, match="unknown extension"):
        vtkcsg.read_scene(tmp_path / "model.stl")
    with pytest.raises(ValueError, match="unknown paper scene"):
        vtkcsg.paper_scene("village", 10)


def test_render_buffers(tmp_path):
    path = tmp_path / "box.csg.json"
    path.write_text('{"format": "vtkcsg-scene", "version": 1, "primitives": '
                    '[{"type": "box", "min": [0, 0, 0], "max": [2, 2, 2]}], '
                    '"nodes": [{"prim": 0}], "root": 0}')
    scene = vtkcsg.read_scene(path)
    image = scene.render(64, 48, position=(1, 1, 10), focal_point=(1, 1, 1), reset_camera=False)
    ids, depth = image["primitive_id"], image["depth"]
    assert ids.shape == (48, 64) and ids.dtype == np.int32 and image["rgb"].shape == (48, 64, 3)
    # The central rays meet the top face z = 2 at a distance of 8 (over the cosine of their
    # small angle); the corners miss (the view is 2 x 8 tan 15 deg = 4.3 high, the box 2).
    centre = depth[23:25, 31:33]
    assert np.all(ids[23:25, 31:33] == 0) and np.all(np.abs(centre - 8) < 0.01)
    assert ids[0, 0] == -1 and np.isinf(depth[0, 0])
    # Row 0 is the top: the up direction (+y) appears at small row indices.
    rows = np.nonzero((ids == 0).any(axis=1))[0]
    top = scene.render(64, 48, position=(1, 1.5, 10), focal_point=(1, 1.5, 1), reset_camera=False)
    rows_lower_view = np.nonzero((top["primitive_id"] == 0).any(axis=1))[0]
    assert rows_lower_view.min() > rows.min()  # the camera moved up: the box moves down
    with pytest.raises(ValueError, match="coincide"):
        scene.render(8, 8, position=(1, 1, 1), focal_point=(1, 1, 1))


def test_scad_through_openscad(tmp_path):
    openscad = shutil.which("openscad")
    if openscad is None:
        pytest.skip("openscad is not installed")
    model = tmp_path / "box.scad"
    model.write_text("difference() { cube([2, 2, 2]); translate([1, 1, 1]) cube([2, 2, 2]); }\n")
    V, F = vtkcsg.read_scene(model).mesh()
    assert closed(F) and abs(volume(V, F) - 7) < 1e-12
    (tmp_path / "syntax.scad").write_text("cube(2\n")
    with pytest.raises(ValueError, match="syntax.scad: .*Parser error"):
        vtkcsg.read_scene(tmp_path / "syntax.scad")
    (tmp_path / "extrude.scad").write_text("linear_extrude(2) difference() { square(2); square(1); }\n")
    V, F = vtkcsg.read_scene(tmp_path / "extrude.scad").mesh()
    assert closed(F) and abs(volume(V, F) - 6) < 1e-12
    # text(), against OpenSCAD's own mesh of it (ASCII STL, float32: 1e-4).
    (tmp_path / "text.scad").write_text("linear_extrude(1) text(\"Ag\", size = 5);\n")
    V, F = vtkcsg.read_scene(tmp_path / "text.scad").mesh()
    subprocess.run([openscad, "-o", str(tmp_path / "text.stl"), str(tmp_path / "text.scad")],
                   check=True, capture_output=True)
    corners = [[float(x) for x in line.split()[1:]]
               for line in (tmp_path / "text.stl").read_text().splitlines()
               if line.strip().startswith("vertex")]
    theirs = volume(np.array(corners), np.arange(len(corners)).reshape(-1, 3))
    assert closed(F) and abs(volume(V, F) - theirs) < 1e-4 * theirs
    (tmp_path / "surface.scad").write_text("surface(file = \"heights.dat\");\n")
    with pytest.raises(ValueError, match="surface.scad: .*unsupported construct 'surface'"):
        vtkcsg.read_scene(tmp_path / "surface.scad")
    with pytest.raises(ValueError, match="'no-such-openscad' not found"):
        vtkcsg.read_scene(model, openscad="no-such-openscad")
