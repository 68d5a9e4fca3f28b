"""vtkcsg.Scene: CSG trees of primitives, their optimizer, point membership and exact mesh."""
from __future__ import annotations

import os
import shutil
import subprocess
from typing import Any, Dict

import numpy as np

from . import _kernel


class Scene:
    """A CSG tree of primitives (boxes, spheres, cylinders, cones, tori, ...), as
    ``read_scene`` or ``paper_scene`` make it: what the ray tracer previews and ``mesh``
    turns into its exact boundary."""

    def __init__(self, kernel_scene: Any, optimizer_stats: Dict[str, Any] | None = None):
        self._scene = kernel_scene
        #: The optimizer's figures (nodes, height and SAH cost before and after) of an
        #: optimized scene, else None.
        self.optimizer_stats = optimizer_stats

    @property
    def primitives(self) -> int:
        """The number of primitives."""
        return self._scene.primitives

    @property
    def height(self) -> int:
        """The longest root-to-leaf path, in edges."""
        return self._scene.height

    def to_json(self) -> str:
        """The scene in vtkCSG's .csg.json format."""
        return self._scene.to_json()

    def optimize(self) -> "Scene":
        """An equivalent tree for fast ray traversal (positive form, SAH treelets, height
        minimisation): the same solid and primitive ids."""
        optimized, stats = self._scene.optimize()
        return Scene(optimized, stats)

    def contains(self, points, threads: int = 0) -> np.ndarray:
        """Whether each point (N x 3) lies in the solid: a bool array; NaN points are False."""
        points = np.ascontiguousarray(points, dtype=np.float64)
        if points.ndim != 2:
            raise ValueError("points must be N x 3")
        return self._scene.contains(points, int(threads)).astype(bool)

    def mesh(self, resolution: int = 32, chord_tolerance: float = 0.0, grouping: int = 8,
             openscad_facets: bool = True, threads: int = 0, return_info: bool = False):
        """The exact boundary mesh ``(V, F)``: each primitive tessellated (``resolution``
        segments per circle, or ``chord_tolerance`` in world units; an OpenSCAD file's
        $fn/$fa/$fs where it gave them) and the tree evaluated by n-ary booleans of
        ``grouping`` meshes at a time. With ``return_info`` also a dict of per-triangle
        ``primitive_id``, ``face_id`` (the ray tracer's ids) and ``flipped``."""
        r = self._scene.mesh(int(resolution), float(chord_tolerance), int(grouping),
                             bool(openscad_facets), int(threads))
        if return_info:
            info = {"primitive_id": r["primitive_id"], "face_id": r["face_id"],
                    "flipped": r["flipped"].astype(bool),
                    "stats": {"booleans": r["booleans"], "whole_tree_at_once": r["whole_tree_at_once"],
                              "seconds": r["seconds"]}}
            return r["points"], r["faces"], info
        return r["points"], r["faces"]

    def render(self, width: int = 300, height: int = 300, position=(0, 0, 1),
               focal_point=(0, 0, 0), view_up=(0, 1, 0), view_angle: float = 30,
               reset_camera: bool = True, background=(0, 0, 0), threads: int = 0
               ) -> Dict[str, Any]:
        """The CPU reference of the GPU ray tracer: one ray per pixel through the tree's
        single-hit traversal, the camera in vtkCamera's meaning (``reset_camera`` frames
        the scene along the view direction first). A dict of images, row 0 the top:
        ``primitive_id`` and ``face_id`` (int32, -1 where the ray misses), ``depth``
        (float32 distance from the camera, inf where it misses), ``normal`` (H x W x 3),
        ``rgb`` (uint8 H x W x 3, headlight shading), ``steps``; and the ``camera`` used."""
        return self._scene.render(int(width), int(height), tuple(map(float, position)),
                                  tuple(map(float, focal_point)), tuple(map(float, view_up)),
                                  float(view_angle), bool(reset_camera),
                                  tuple(map(float, background)), int(threads))


def read_scene(path: str | os.PathLike, openscad: str = "openscad",
               timeout: float = 300) -> Scene:
    """A scene file: .csg.json (vtkCSG's format), .csg (the tree OpenSCAD exports) or .scad,
    an OpenSCAD program, which the ``openscad`` program (OpenSCAD's own evaluator, found on
    PATH) turns into that tree within ``timeout`` seconds. Errors are ``ValueError``."""
    path = os.fspath(path)
    if not path.endswith(".scad"):
        return Scene(_kernel.read_scene(path))
    program = shutil.which(openscad)
    if program is None:
        raise ValueError(f"{path}: cannot evaluate it: '{openscad}' not found (install OpenSCAD, "
                         "e.g. apt-get install openscad)")
    try:
        run = subprocess.run([program, "-o", "-", "--export-format", "csg", path],
                             capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise ValueError(f"{path}: {program} took longer than {timeout} s") from None
    if run.returncode != 0:
        said = "; ".join(line for line in run.stderr.splitlines() if line.startswith("ERROR"))
        raise ValueError(f"{path}: {program} failed: {said or run.stderr.strip()}")
    return Scene(_kernel.read_openscad_tree(run.stdout, path))


def paper_scene(name: str, size: int, seed: int = 1) -> Scene:
    """A procedural scene of the CSG tree layout paper: ``"city"`` (``size`` primitives),
    ``"cheese"`` (``size`` holes) or ``"satellites"`` (``size`` satellites)."""
    return Scene(_kernel.paper_scene(name.lower(), int(size), int(seed)))
