#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Manifold's own regression pairs through `vtkcsg boolean --exact`, against manifold3d (Mesh64,
doubles) on the same polygons: the reference where CGAL has none (self-intersecting inputs).

usage: manifold_reference.py VTKCSG DATA WORKDIR

Every result vtkcsg returns must have manifold3d's volume within 1e-6 (relative); a refusal is
reported with its message. Exits 125 (skipped) without the shared data.
"""
import json
import os
import subprocess
import sys

import numpy as np
from manifold3d import Manifold, Mesh64

PAIRS = [("Cray_left", "Cray_right"), ("Generic_Twin_7081.1.t0_left", "Generic_Twin_7081.1.t0_right"),
         ("Generic_Twin_7863.1.t0_left", "Generic_Twin_7863.1.t0_right"),
         ("Havocglass8_left", "Havocglass8_right"), ("hull-body", "hull-mask"),
         ("self_intersectA", "self_intersectB"), ("Offset1", "Offset2"), ("Offset3", "Offset4")]
OPERATIONS = [("0 | 1", "union"), ("0 - 1", "difference"), ("0 & 1", "intersection")]
RELATIVE = 1e-6


def read_obj(path):
    """Vertices and polygons as listed (1-based, negative relative indices, v/vt/vn forms)."""
    points, polygons = [], []
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "v":
                points.append([float(w) for w in words[1:4]])
            elif words[0] == "f":
                ids = [int(w.split("/")[0]) for w in words[1:]]
                polygons.append([i - 1 if i > 0 else len(points) + i for i in ids])
    return np.array(points, dtype=np.float64), polygons


def write_off(path, points, polygons):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(points)} {len(polygons)} 0\n")
        f.writelines(f"{x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in points)
        f.writelines(f"{len(p)} {' '.join(map(str, p))}\n" for p in polygons)


def solid(points, polygons):
    """The polygons fanned from corner 0 (as the kernel splits bent quads), welded."""
    triangles = [(p[0], p[k], p[k + 1]) for p in polygons for k in range(1, len(p) - 1)]
    mesh = Mesh64(vert_properties=np.ascontiguousarray(points),
                  tri_verts=np.ascontiguousarray(np.array(triangles, dtype=np.uint64)))
    mesh.merge()
    return Manifold(mesh)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    vtkcsg, data, work = sys.argv[1:]
    folder = os.path.join(data, "meshes", "manifold-test-models")
    if not os.path.isdir(folder):
        print(f"shared data not found under {folder}: SKIPPED")
        return 125
    os.makedirs(work, exist_ok=True)
    failures, whole, refused, compared = [], 0, 0, 0
    for left, right in PAIRS:
        inputs = [read_obj(os.path.join(folder, name + ".obj")) for name in (left, right)]
        files = []
        for name, (points, polygons) in zip((left, right), inputs):
            files.append(os.path.join(work, name + ".off"))
            write_off(files[-1], points, polygons)
        a, b = (solid(points, polygons) for points, polygons in inputs)
        references = {"union": a + b, "difference": a - b, "intersection": a ^ b}
        for expression, operation in OPERATIONS:
            reference = references[operation]
            expected = reference.volume() if reference.status().name == "NoError" else float("nan")
            stats = os.path.join(work, f"{left}-{operation}.json")
            run = subprocess.run([vtkcsg, "boolean", "--exact", "-e", expression, "-o",
                                  os.path.join(work, f"{left}-{operation}.vtp"), "--stats", stats,
                                  *files], capture_output=True, text=True)
            if run.returncode != 0:
                refused += 1
                print(f"{left:28} {operation:12} refused: {run.stderr.strip()[:140]}")
                continue
            whole += 1
            with open(stats) as f:
                volume = json.load(f)["volume"]
            close = abs(volume - expected) <= RELATIVE * abs(expected)
            compared += not np.isnan(expected)
            print(f"{left:28} {operation:12} volume {volume:.12g} (manifold3d {expected:.12g})")
            if not np.isnan(expected) and not close:
                failures.append(f"{left} {operation}: {volume!r}, manifold3d {expected!r}")
    print(f"{whole} of {len(PAIRS) * len(OPERATIONS)} returned ({compared} compared), {refused} refused")
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
