"""vtkCSG for Python: exact n-ary booleans of closed meshes (QuickCSG), CSG scenes of
primitives (their optimizer, point membership, exact mesh and reference render) and visual
hulls of silhouettes.

Two packages share the name ``vtkcsg`` and this file:

- the pip package (``pip install <checkout>``, any CPython >= 3.10): the VTK-free kernels on
  numpy arrays and PyVista meshes, whatever VTK is installed;

  >>> V, F = vtkcsg.boolean([(V0, F0), (V1, F1)], "0 - 1")
  >>> V, F = vtkcsg.read_scene("model.csg").mesh()
  >>> V, F = vtkcsg.visual_hull(masks, vtkcsg.read_cameras("cameras.json"), box=bounds)

- the CMake build's VTK classes for Debian's ``/usr/bin/python3`` and its VTK 9.1
  (``from vtkcsg import vtkNaryBooleanPolyDataFilter, vtkCSGTreeReader``).

Where both are on ``sys.path`` (the pip package in a venv of ``/usr/bin/python3`` made with
``--system-site-packages``, the build's ``lib/python3/dist-packages`` on ``PYTHONPATH``) they
are one package with both APIs, whichever comes first.
"""
from importlib.util import find_spec as _find_spec
from pkgutil import extend_path as _extend_path

__path__ = _extend_path(__path__, __name__)
__all__ = []

if _find_spec(__name__ + "._kernel"):
    from ._boolean import BooleanStatistics, boolean, paper_case
    from ._scene import Scene, paper_scene, read_scene
    from ._visual_hull import Camera, read_cameras, visual_hull

    __all__ += ["boolean", "BooleanStatistics", "paper_case", "Scene", "paper_scene",
                "read_scene", "Camera", "read_cameras", "visual_hull"]

if _find_spec(__name__ + "._vtk_classes"):
    from . import _vtk_classes
    from ._vtk_classes import *  # noqa: F401,F403

    __all__ += [name for name in vars(_vtk_classes) if name.startswith("vtk")]
