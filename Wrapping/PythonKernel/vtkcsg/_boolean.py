"""vtkcsg.boolean: numpy and PyVista in and out of the kernel (vtkcsg._kernel)."""
from __future__ import annotations

from typing import Any, Dict, List, Sequence, Tuple, Union

import numpy as np

from . import _kernel

MeshArrays = Tuple[np.ndarray, np.ndarray]
BooleanStatistics = Dict[str, Any]


def _is_pyvista(mesh: Any) -> bool:
    return type(mesh).__module__.startswith("pyvista") and hasattr(mesh, "faces")


def _arrays(mesh: Any, index: int) -> MeshArrays:
    """Points (float64, C order) and faces (int64, M x k) of a (V, F) pair or a PolyData."""
    if _is_pyvista(mesh):
        triangles = mesh.triangulate()
        points = np.asarray(triangles.points, dtype=np.float64)
        faces = np.asarray(triangles.faces, dtype=np.int64).reshape(-1, 4)[:, 1:]
    else:
        try:
            points, faces = mesh
        except (TypeError, ValueError):
            raise TypeError(f"mesh {index}: give a (V, F) pair or a pyvista.PolyData") from None
        points = np.asarray(points, dtype=np.float64)
        faces = np.asarray(faces)
        if faces.dtype.kind not in "iu":
            raise TypeError(f"mesh {index}: faces must be integers, not {faces.dtype}")
        faces = faces.astype(np.int64, copy=False)
    if points.ndim != 2 or faces.ndim != 2:
        raise ValueError(f"mesh {index}: points must be N x 3 and faces M x k")
    return np.ascontiguousarray(points), np.ascontiguousarray(faces)


def boolean(meshes: Sequence[Union[MeshArrays, Any]], expression: str, threads: int = 0,
            return_info: bool = False):
    """The boolean function ``expression`` of closed, outward-oriented meshes, exactly.

    ``expression`` is over the 0-based indices of ``meshes``: ``|`` union, ``&``
    intersection, ``-`` difference, ``^`` exclusive or, ``~`` complement, parentheses, ranges
    inside ``union(a..b)``, ``intersection(...)``, ``xor(...)``, ``atleast(k, ...)``, and the
    shorthands ``union``, ``intersection``, ``xor`` and ``minK`` over all meshes.

    For ``(V, F)`` inputs the result is ``(V, F)`` (float64 points, int64 triangles), and
    with ``return_info`` also a dict: ``input_index``, ``input_cell_id`` and ``flipped`` per
    triangle (where it came from) and ``stats`` (the kernel's figures). When any input is a
    ``pyvista.PolyData`` the result is one, its cell data ``InputIndex``, ``InputCellId`` and
    ``Flipped`` and its ``user_dict`` the stats. The kernel runs without the GIL on
    ``threads`` threads (0: all). A bad input or expression raises ``ValueError`` with the
    kernel's message.
    """
    meshes = list(meshes)
    arrays: List[MeshArrays] = [_arrays(mesh, i) for i, mesh in enumerate(meshes)]
    result = _kernel.boolean([v for v, _ in arrays], [f for _, f in arrays], expression,
                             int(threads))
    info = {"input_index": result["input_index"], "input_cell_id": result["input_cell_id"],
            "flipped": result["flipped"].astype(bool), "stats": result["stats"]}
    if any(_is_pyvista(mesh) for mesh in meshes):
        import pyvista

        faces = result["faces"]
        cells = np.hstack([np.full((len(faces), 1), 3, dtype=np.int64), faces]).ravel()
        output = pyvista.PolyData(result["points"], faces=cells)
        output.cell_data["InputIndex"] = info["input_index"]
        output.cell_data["InputCellId"] = info["input_cell_id"]
        output.cell_data["Flipped"] = info["flipped"].astype(np.uint8)
        output.user_dict.update(result["stats"])
        return output
    if return_info:
        return result["points"], result["faces"], info
    return result["points"], result["faces"]


def paper_case(name: str, seed: int = 1) -> Tuple[List[MeshArrays], str]:
    """A benchmark case of the QuickCSG paper (``"t1"``, ``"t2"``, ``"sphere-sphere"``,
    ``"cubes30"``, ``"t1-100k"``, ``"t1-1m"``): its meshes as ``(V, F)`` triangle pairs and
    the expression over them, for ``boolean(meshes, expression)``."""
    case = _kernel.paper_case(name, int(seed))
    return list(case["meshes"]), case["expression"]
