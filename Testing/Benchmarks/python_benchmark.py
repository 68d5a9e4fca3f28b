#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""vtkcsg.boolean (pip) from Python against its own kernel time and against manifold3d and
vtkbool on the same triangles, numpy in and numpy out, in one run.

usage: python_benchmark.py [--threads N] [--repeat R] [CASE...]   (default sphere-sphere t1 t2)

Run it in a venv holding the pip package and the peers:
  python3 -m venv v && v/bin/pip install <checkout> manifold3d && v/bin/python python_benchmark.py
For each case: the best of R calls of vtkcsg.boolean (wall time, conversions included) beside
the kernel's own total of that call (stats kernel_s), the call's overhead over it (absolute
and relative), manifold3d's time from the same numpy arrays to a numpy mesh (Mesh64 in,
to_mesh out) and the ratio; vtkbool where it imports. Then the process's peak memory.
"""
import argparse
import os
import resource
import sys
import time

import numpy as np

import vtkcsg

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
PEER_OPERATION = {"t1": "split-difference:25", "t1-100k": "split-difference:25",
                  "t1-1m": "split-difference:25", "t2": "min2", "sphere-sphere": "difference",
                  "cubes30": "union"}


def best_of(repeat, call):
    best, result = None, None
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        seconds = time.perf_counter() - start
        if best is None or seconds < best[0]:
            best = (seconds, result)
    return best


def volume(points, faces):
    a, b, c = (points[faces[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="*", default=["sphere-sphere", "t1", "t2"])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    try:
        import manifold3d
        from manifold_peer import evaluate
    except ImportError as missing:
        manifold3d = None
        print(f"manifold3d: not importable ({missing}): pip install manifold3d")
    try:
        import vtkbool  # noqa: F401  (its wheel: CPython 3.12 and vtk 9.6 only)
        print("vtkbool: importable, but it takes vtkPolyData pairs only: see its own benchmark")
    except ImportError:
        print(f"vtkbool: not installable here (its PyPI wheel is cp312 with vtk 9.6; this is "
              f"CPython {sys.version_info.major}.{sys.version_info.minor})")
    for name in args.cases:
        meshes, expression = vtkcsg.paper_case(name)
        triangles = sum(len(f) for _, f in meshes)
        wall, (V, F, info) = best_of(args.repeat, lambda: vtkcsg.boolean(
            meshes, expression, threads=args.threads, return_info=True))
        kernel = info["stats"]["kernel_s"]
        line = (f"{name:14s} {triangles:8d} input triangles: vtkcsg.boolean {wall:.4f} s, kernel "
                f"{kernel:.4f} s, overhead {1e3 * (wall - kernel):.2f} ms "
                f"({100 * (wall - kernel) / kernel:.1f} %), volume {volume(V, F):.6f}")
        if manifold3d is not None:
            def peer():
                solids = [manifold3d.Manifold(manifold3d.Mesh64(
                    vert_properties=v, tri_verts=f.astype(np.uint64))) for v, f in meshes]
                out = evaluate(PEER_OPERATION[name], solids).to_mesh()
                return np.asarray(out.vert_properties), np.asarray(out.tri_verts)
            peer_wall, (pv, pf) = best_of(max(1, args.repeat // 2), peer)
            line += (f"; manifold3d {peer_wall:.4f} s (vtkcsg {peer_wall / wall:.2f}x faster), "
                     f"volume {volume(pv[:, :3].astype(np.float64), pf.astype(np.int64)):.6f}")
        print(line, flush=True)
    print(f"peak memory: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.1f} MiB")


if __name__ == "__main__":
    main()
