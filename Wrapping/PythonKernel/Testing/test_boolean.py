"""vtkcsg.boolean through pip's install: numpy spheres against manifold3d (Mesh64, the same
triangles) within 1e-6 and against inclusion-exclusion, closed output, provenance, the errors
of bad input, and PyVista in and out where PyVista is installed."""
from collections import Counter

import numpy as np
import pytest

import vtkcsg


def icosphere(centre, radius, subdivisions=3):
    """A closed, outward triangulated sphere: an icosahedron subdivided and projected."""
    t = (1 + 5 ** 0.5) / 2
    points = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
              (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    points = [np.array(p, dtype=float) / np.linalg.norm(p) for p in points]
    for _ in range(subdivisions):
        middle = {}

        def between(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = points[a] + points[b]
                points.append(p / np.linalg.norm(p))
                middle[key] = len(points) - 1
            return middle[key]

        faces = [g for a, b, c in faces for g in
                 ((a, between(a, b), between(c, a)), (b, between(b, c), between(a, b)),
                  (c, between(c, a), between(b, c)),
                  (between(a, b), between(b, c), between(c, a)))]
    return np.asarray(points) * radius + np.asarray(centre, dtype=float), np.asarray(faces)


def volume(points, faces):
    a, b, c = (points[faces[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


def closed(faces):
    """Each directed edge walked as often as its reverse (xor's solids touch along a curve)."""
    edges = Counter(map(tuple, np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])))
    return all(edges[(b, a)] == n for (a, b), n in edges.items())


A = icosphere((0, 0, 0), 1.0)
B = icosphere((1.2, 0.3, 0.1), 0.8)


@pytest.mark.parametrize("expression", ["0 | 1", "0 & 1", "0 - 1", "0 ^ 1"])
def test_against_manifold3d(expression):
    manifold3d = pytest.importorskip("manifold3d")
    V, F = vtkcsg.boolean([A, B], expression)
    assert V.dtype == np.float64 and F.dtype == np.int64 and F.shape[1] == 3
    assert closed(F)
    solids = [manifold3d.Manifold(manifold3d.Mesh64(vert_properties=v, tri_verts=f.astype(np.uint64)))
              for v, f in (A, B)]
    union, both = solids[0] + solids[1], solids[0] ^ solids[1]
    reference = {"0 | 1": union, "0 & 1": both, "0 - 1": solids[0] - solids[1]}
    want = reference[expression].volume() if expression in reference else \
        union.volume() - both.volume()
    assert abs(volume(V, F) - want) <= 1e-6 * want


def test_inclusion_exclusion_and_provenance():
    volumes = {e: volume(*vtkcsg.boolean([A, B], e)) for e in ("0 | 1", "0 & 1")}
    assert abs(volumes["0 | 1"] + volumes["0 & 1"] - volume(*A) - volume(*B)) < 1e-9
    V, F, info = vtkcsg.boolean([A, B], "0 - 1", threads=2, return_info=True)
    assert set(np.unique(info["input_index"])) == {0, 1}
    # A difference keeps the first solid's faces as they are and the second's turned inward.
    assert np.array_equal(info["flipped"], info["input_index"] == 1)
    assert info["input_cell_id"].min() >= 0 and info["stats"]["input_facets"] == len(A[1]) + len(B[1])


def test_bad_input_raises():
    V, F = A
    with pytest.raises(ValueError, match="uses point"):
        vtkcsg.boolean([(V, F + len(V))], "0")
    with pytest.raises(ValueError):
        vtkcsg.boolean([(np.where(np.arange(len(V))[:, None] == 3, np.nan, V), F)], "0")
    with pytest.raises(ValueError, match="column"):
        vtkcsg.boolean([A, B], "0 |")
    with pytest.raises(ValueError):
        vtkcsg.boolean([(V, F[1:])], "0")  # a face missing: open
    with pytest.raises(TypeError):
        vtkcsg.boolean([(V, F.astype(float))], "0")


def test_pyvista_in_and_out():
    pyvista = pytest.importorskip("pyvista")
    meshes = [pyvista.PolyData(v, faces=np.hstack([np.full((len(f), 1), 3), f]).ravel())
              for v, f in (A, B)]
    output = vtkcsg.boolean(meshes, "0 | 1")
    V, F = vtkcsg.boolean([A, B], "0 | 1")
    assert isinstance(output, pyvista.PolyData)
    assert abs(output.volume - volume(V, F)) <= 1e-9 * volume(V, F)
    assert set(output.cell_data.keys()) >= {"InputIndex", "InputCellId", "Flipped"}


def test_paper_case():
    meshes, expression = vtkcsg.paper_case("sphere-sphere")
    assert len(meshes) == 2 and all(f.shape[1] == 3 for _, f in meshes)
    V, F = vtkcsg.boolean(meshes, expression)
    assert closed(F) and 0 < volume(V, F) < volume(*meshes[0])  # a difference
    with pytest.raises(ValueError, match="unknown paper case"):
        vtkcsg.paper_case("t0")
