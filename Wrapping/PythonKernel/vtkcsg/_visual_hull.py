"""vtkcsg.visual_hull: the visual hull of numpy masks seen by calibrated cameras (QuickCSG
§9.1), and the cameras: pinhole P = K [R | t] as in OpenCV and Middlebury."""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import List, Sequence, Tuple

import numpy as np

from . import _kernel


@dataclass
class Camera:
    """A calibrated pinhole camera, ``P = K [R | t]``: camera frame x right, y down, z forward,
    ``x_cam = R X + t``; pixel (u, v) with u right, v down, pixel (i, j) centred at (i, j)
    (column i, row j of a mask). ``width`` and ``height`` 0 mean unknown."""

    K: np.ndarray
    R: np.ndarray
    t: np.ndarray
    width: int = 0
    height: int = 0
    image: str = ""

    def __post_init__(self):
        self.K = np.asarray(self.K, dtype=np.float64).reshape(3, 3)
        self.R = np.asarray(self.R, dtype=np.float64).reshape(3, 3)
        self.t = np.asarray(self.t, dtype=np.float64).reshape(3)

    @classmethod
    def _of(cls, d) -> "Camera":
        return cls(d["K"], d["R"], d["t"], d["width"], d["height"], d["image"])

    @classmethod
    def from_projection(cls, P, width: int = 0, height: int = 0) -> "Camera":
        """The camera of a 3 x 4 projection matrix (any non-zero scale), by RQ decomposition."""
        camera = cls._of(_kernel.camera_from_projection(np.ascontiguousarray(P, np.float64)))
        camera.width, camera.height = int(width), int(height)
        return camera

    @classmethod
    def look_at(cls, eye, target, up, focal: float, width: int, height: int) -> "Camera":
        """A camera at ``eye`` looking at ``target``, image up along ``up``, square pixels of
        focal length ``focal`` (pixels), principal point at the image centre."""
        return cls._of(_kernel.look_at_camera(tuple(map(float, eye)), tuple(map(float, target)),
                                              tuple(map(float, up)), float(focal), int(width),
                                              int(height)))

    @property
    def P(self) -> np.ndarray:
        """The 3 x 4 projection matrix ``K [R | t]``."""
        return self.K @ np.hstack([self.R, self.t[:, None]])

    @property
    def center(self) -> np.ndarray:
        """The optical centre ``-R^T t``."""
        return -self.R.T @ self.t

    def project(self, points) -> Tuple[np.ndarray, np.ndarray]:
        """Pixels (N x 2, u and v) of world points (N x 3), and their depths (N)."""
        x = np.asarray(points, dtype=np.float64) @ self.R.T + self.t
        uvw = x @ self.K.T
        return uvw[:, :2] / uvw[:, 2:], x[:, 2]


def read_cameras(path: str | os.PathLike) -> List[Camera]:
    """A camera file: JSON (``[{"image", "K", "R", "t", "width", "height"}, ...]``, K and R
    row-major) when the name ends in ``.json``, else Middlebury's ``_par.txt``."""
    return [Camera._of(d) for d in _kernel.read_cameras(os.fspath(path))]


def _mask(mask, index: int) -> np.ndarray:
    mask = np.asarray(mask)
    if mask.ndim != 2:
        raise ValueError(f"mask {index}: give a 2-D array (rows x columns), not {mask.shape}")
    if mask.dtype == bool:
        return np.ascontiguousarray(mask, dtype=np.uint8) * np.uint8(255)
    if mask.dtype != np.uint8:
        raise TypeError(f"mask {index}: give bool or uint8, not {mask.dtype}")
    return np.ascontiguousarray(mask)


def visual_hull(masks: Sequence[np.ndarray], cameras: Sequence[Camera], box=None,
                depth_range=None, threshold: float = 127, invert: bool = False,
                open_size: int = 0, close_size: int = 0, tolerance: float = 1.0,
                minimum_area: float = 4, threads: int = 0, return_info: bool = False):
    """The visual hull of silhouettes: one viewing cone per view, all intersected in one
    n-ary boolean pass (QuickCSG §9.1), as a closed triangle mesh ``(V, F)``.

    ``masks[i]`` (rows x columns, bool or uint8 grey) is seen by ``cameras[i]``; its object
    is where the grey value exceeds ``threshold`` (below it with ``invert``), opened and
    closed by discs of ``open_size`` and ``close_size`` pixels, its contours simplified to
    ``tolerance`` pixels and regions under ``minimum_area`` square pixels dropped. Each cone
    spans ``box`` (``(xmin, ymin, zmin, xmax, ymax, zmax)``, which also clips the hull) or
    the depths ``depth_range = (near, far)``. With ``return_info`` also a dict:
    ``cone_index`` per triangle (the view whose cone it lies on; ``len(masks)`` for the
    box) and ``stats``. Bad masks, cameras or silhouettes raise ``ValueError`` naming the
    view."""
    masks = [_mask(m, i) for i, m in enumerate(masks)]
    cameras = list(cameras)
    if (box is None) == (depth_range is None):
        raise ValueError("give either box or depth_range")
    near, far = (0.0, 0.0) if depth_range is None else map(float, depth_range)
    options = _kernel.SilhouetteOptions()
    options.threshold, options.invert = float(threshold), bool(invert)
    options.open_size, options.close_size = int(open_size), int(close_size)
    options.tolerance, options.minimum_area = float(tolerance), float(minimum_area)

    def stacked(name, shape):
        return np.ascontiguousarray(
            np.array([getattr(c, name) for c in cameras], dtype=np.float64).reshape((-1,) + shape))

    r = _kernel.visual_hull(masks, stacked("K", (3, 3)), stacked("R", (3, 3)), stacked("t", (3,)),
                            [(int(c.width), int(c.height)) for c in cameras],
                            [] if box is None else [float(x) for x in box], near, far, options,
                            int(threads))
    if return_info:
        return r["points"], r["faces"], {"cone_index": r["cone_index"], "stats": r["stats"]}
    return r["points"], r["faces"]
