"""vtkCSG's kernels for any Python: exact n-ary booleans of closed meshes (QuickCSG) and CSG
scenes of primitives (their optimizer, point membership and exact mesh).

Meshes are ``(V, F)`` pairs of numpy arrays (points float64 N x 3, faces int M x k) or
PyVista ``PolyData``; no VTK is needed for the first, and the second works with whatever
VTK and PyVista are installed, since the kernel never touches VTK.

>>> V, F = vtkcsg.boolean([(V0, F0), (V1, F1)], "0 - 1")
>>> V, F = vtkcsg.read_scene("model.csg").mesh()
"""
from ._boolean import BooleanStatistics, boolean, paper_case
from ._scene import Scene, paper_scene, read_scene

__all__ = ["boolean", "BooleanStatistics", "paper_case", "Scene", "paper_scene", "read_scene"]
