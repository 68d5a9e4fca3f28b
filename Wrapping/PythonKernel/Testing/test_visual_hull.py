"""vtkcsg.visual_hull through pip's install: masks of a sphere rendered by ray casting in numpy
and seen by eight cameras; the hull is closed, contains the sphere and has the volume numpy's
voxel carving of the same masks gives; box and depth range agree; cameras round-trip through
files and projection matrices; bad masks and cameras are refused, naming the view."""
import json
from pathlib import Path

import numpy as np
import pytest

import vtkcsg
from test_boolean import closed, volume

RADIUS, DISTANCE, SIZE, FOCAL = 1.0, 4.0, 96, 110.0
BOX = (-1.5, -1.5, -1.5, 1.5, 1.5, 1.5)


def ring_cameras(count=8):
    """Cameras around the sphere, alternately above and below its equator."""
    cameras = []
    for k in range(count):
        a, h = 2 * np.pi * k / count, 0.6 if k % 2 else -0.6
        eye = DISTANCE * np.array([np.cos(a), np.sin(a), h]) / np.sqrt(1 + h * h)
        cameras.append(vtkcsg.Camera.look_at(eye, (0, 0, 0), (0, 0, 1), FOCAL, SIZE, SIZE))
    return cameras


def sphere_mask(camera):
    """Pixels whose centre ray passes within RADIUS of the origin."""
    j, i = np.mgrid[0:camera.height, 0:camera.width]
    pixels = np.stack([i.ravel(), j.ravel(), np.ones(i.size)])
    rays = (camera.R.T @ np.linalg.solve(camera.K, pixels)).T
    rays /= np.linalg.norm(rays, axis=1, keepdims=True)
    miss = np.linalg.norm(np.cross(camera.center, rays), axis=1)
    return (miss < RADIUS).reshape(camera.height, camera.width)


CAMERAS = ring_cameras()
MASKS = [sphere_mask(c) for c in CAMERAS]


def carved_volume(masks, cameras, cells=96):
    """Voxel carving: cell centres whose nearest pixel is set in every mask."""
    axis = BOX[0] + (np.arange(cells) + 0.5) * (BOX[3] - BOX[0]) / cells
    points = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3)
    inside = np.ones(len(points), dtype=bool)
    for mask, camera in zip(masks, cameras):
        uv, _ = camera.project(points)
        i, j = np.rint(uv[:, 0]).astype(int), np.rint(uv[:, 1]).astype(int)
        seen = (i >= 0) & (i < camera.width) & (j >= 0) & (j < camera.height)
        inside &= seen
        inside[seen] &= mask[j[seen], i[seen]]
    return inside.sum() * ((BOX[3] - BOX[0]) / cells) ** 3


def winding_numbers(points, V, F):
    """The generalized winding number of a closed mesh at each point (solid angles)."""
    a, b, c = (V[F[:, k]][None, :, :] - points[:, None, :] for k in range(3))
    la, lb, lc = (np.linalg.norm(x, axis=2) for x in (a, b, c))
    det = np.einsum("pti,pti->pt", a, np.cross(b, c))
    dot = lambda x, y: np.einsum("pti,pti->pt", x, y)
    div = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb
    return np.arctan2(det, div).sum(axis=1) / (2 * np.pi)


@pytest.fixture(scope="module")
def hull():
    return vtkcsg.visual_hull(MASKS, CAMERAS, box=BOX, tolerance=0, return_info=True)


def test_closed_and_carved_volume(hull):
    V, F, info = hull
    assert V.dtype == np.float64 and F.shape[1] == 3 and closed(F)
    carved = carved_volume(MASKS, CAMERAS)
    assert abs(volume(V, F) - carved) < 0.015 * carved
    assert volume(V, F) > 4 / 3 * np.pi * RADIUS ** 3
    assert info["stats"]["cones"] == len(CAMERAS) and info["stats"]["kernel_s"] > 0


def test_contains_the_sphere(hull):
    V, F, _ = hull
    rng = np.random.default_rng(3)
    directions = rng.normal(size=(300, 3))
    # A pixel at the sphere spans DISTANCE / FOCAL: the outline may cut half of one inward.
    inner = 0.95 * RADIUS * directions / np.linalg.norm(directions, axis=1, keepdims=True)
    outer = 1.6 * inner / 0.95
    assert np.all(np.abs(winding_numbers(inner, V, F) - 1) < 1e-6)
    assert np.all(np.abs(winding_numbers(outer, V, F)) < 1e-6)


def test_every_view_carves(hull):
    _, F, info = hull
    views = info["cone_index"]
    assert len(views) == len(F)
    assert set(np.unique(views)) <= set(range(len(CAMERAS) + 1))
    assert set(range(len(CAMERAS))) <= set(np.unique(views))


def test_depth_range_matches_box(hull):
    V, F = vtkcsg.visual_hull(MASKS, CAMERAS, depth_range=(DISTANCE - 2, DISTANCE + 2),
                              tolerance=0)
    assert closed(F)
    assert abs(volume(V, F) - volume(*hull[:2])) < 1e-9


def test_cameras_round_trip(tmp_path):
    camera = CAMERAS[1]
    back = vtkcsg.Camera.from_projection(3.7 * camera.P, SIZE, SIZE)
    for a, b in ((back.K, camera.K), (back.R, camera.R), (back.t, camera.t)):
        assert np.allclose(a, b, atol=1e-9)
    path = tmp_path / "cameras.json"
    path.write_text(json.dumps([{"image": f"view{k}.png", "K": c.K.ravel().tolist(),
                                 "R": c.R.ravel().tolist(), "t": c.t.tolist(),
                                 "width": c.width, "height": c.height}
                                for k, c in enumerate(CAMERAS)]))
    read = vtkcsg.read_cameras(path)
    assert [c.image for c in read] == [f"view{k}.png" for k in range(len(CAMERAS))]
    assert all(np.array_equal(a.P, b.P) for a, b in zip(read, CAMERAS))


def test_middlebury_cameras():
    # The shared data beside the checkout, as the CMake tests find it.
    par = Path(__file__).parents[3] / "../shared/data/multiview/dinoSparseRing/dinoSR_par.txt"
    if not par.is_file():
        pytest.skip(f"{par} absent")
    cameras = vtkcsg.read_cameras(par)
    assert len(cameras) == 16 and cameras[0].image == "dinoSR0001.png"
    for c in cameras:
        assert np.allclose(c.R @ c.R.T, np.eye(3), atol=1e-5) and c.K[2, 2] == 1


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="1 masks for 2 cameras"):
        vtkcsg.visual_hull(MASKS[:1], CAMERAS[:2], box=BOX)
    with pytest.raises(ValueError, match="view 1"):
        vtkcsg.visual_hull([MASKS[0], np.zeros_like(MASKS[1])], CAMERAS[:2], box=BOX)
    with pytest.raises(ValueError, match="view 0: the mask is 48x96"):
        vtkcsg.visual_hull([MASKS[0][:, :48]], CAMERAS[:1], box=BOX)
    skewed = vtkcsg.Camera(CAMERAS[0].K, 2 * CAMERAS[0].R, CAMERAS[0].t)
    with pytest.raises(ValueError, match="view 0.*rotation"):
        vtkcsg.visual_hull(MASKS[:1], [skewed], box=BOX)
    with pytest.raises(TypeError, match="bool or uint8"):
        vtkcsg.visual_hull([MASKS[0].astype(float)], CAMERAS[:1], box=BOX)
    with pytest.raises(ValueError, match="either box or depth_range"):
        vtkcsg.visual_hull(MASKS, CAMERAS)
    with pytest.raises(ValueError, match="minimum below its maximum"):
        vtkcsg.visual_hull(MASKS, CAMERAS, box=(1, 0, 0, 0, 1, 1))
