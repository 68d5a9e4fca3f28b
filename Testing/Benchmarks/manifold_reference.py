#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Manifold's own regression pairs through `vtkcsg boolean`, against manifold3d (Mesh64,
doubles) on the same polygons: the reference where CGAL has none (self-intersecting inputs).

usage: manifold_reference.py VTKCSG DATA WORKDIR

Every result vtkcsg returns must have manifold3d's volume within 1e-6 (relative); a refusal is
reported with its message. The pairs with an input that crosses itself (CGAL finds it: 7081's
left and right, 7863's right, self_intersectA) must be refused: the exact kernel makes no
vertices between facets of one input, so a result there would be wrong (7081's intersection was
1.6e-6 off, with exit status 0, before it refused them). Two of them must go
through `--volumetric` (level sets) with the volume of the solids by the positive winding rule
within 2 % (plus three standard errors): a Monte Carlo count of a million random points that
`vtkcsg crop` classifies by exact winding numbers. manifold3d is no reference there: on
self_intersectA its union has 4 % more volume than the positive rule gives. Exits 125 (skipped)
without the shared data.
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
# Self-intersecting inputs: the volumetric boolean answers them, within a few voxels (7863 has
# features thinner than the automatic voxel, its box's diagonal / 256).
SELF_INTERSECTING = {"Generic_Twin_7863.1.t0_left": "0.25", "self_intersectA": "auto"}
CROSSING_ITSELF = {"Generic_Twin_7081.1.t0_left", "Generic_Twin_7863.1.t0_left", "self_intersectA"}
VOLUMETRIC_RELATIVE = 0.02
SAMPLES = 1000000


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


def crop(vtkcsg, solid, points, output):
    """How many of the points `vtkcsg crop` keeps inside the solid (written to output)."""
    stats = output + ".json"
    subprocess.run([vtkcsg, "crop", solid, "--points", points, "-o", output, "--stats", stats],
                   check=True, capture_output=True)
    with open(stats) as f:
        return json.load(f)["points_in"]


def winding_volumes(vtkcsg, files, points, work, name):
    """Union, difference and intersection volumes (and their standard errors) of the two
    inputs by the positive winding rule, from random points in their box."""
    box = np.vstack([p for p, _ in points])
    lo, hi = box.min(axis=0), box.max(axis=0)
    cloud = os.path.join(work, name + "-samples.xyz")
    samples = lo + (hi - lo) * np.random.default_rng(1).random((SAMPLES, 3))
    np.savetxt(cloud, samples, fmt="%.17g")
    in_a = crop(vtkcsg, files[0], cloud, os.path.join(work, name + "-in-a.xyz"))
    in_b = crop(vtkcsg, files[1], cloud, os.path.join(work, name + "-in-b.xyz"))
    in_both = crop(vtkcsg, files[1], os.path.join(work, name + "-in-a.xyz"),
                   os.path.join(work, name + "-in-both.xyz"))
    counts = {"union": in_a + in_b - in_both, "difference": in_a - in_both, "intersection": in_both}
    volume = float(np.prod(hi - lo))
    return {op: (volume * k / SAMPLES, volume * np.sqrt(k / SAMPLES * (1 - k / SAMPLES) / SAMPLES))
            for op, k in counts.items()}


def volumetric(vtkcsg, expression, voxel, files, work, name, reference, failures):
    """The same boolean on level sets: exit 0 and the positive rule's volume within 2 %."""
    stats = os.path.join(work, name + "-volumetric.json")
    run = subprocess.run([vtkcsg, "boolean", "--volumetric", voxel, "-e", expression, "-o",
                          os.path.join(work, name + "-volumetric.vtp"), "--stats", stats, *files],
                         capture_output=True, text=True)
    if run.returncode != 0:
        failures.append(f"{name} --volumetric: {run.stderr.strip()[:140]}")
        return
    with open(stats) as f:
        figures = json.load(f)
    volume, (expected, error) = figures["volume"], reference
    print(f"{'':28} {'':12} --volumetric {voxel}: volume {volume:.6g} (winding rule {expected:.6g}"
          f" +- {error:.2g}, {100 * (volume / expected - 1):+.2f} %, voxel "
          f"{figures['voxel_size']:.3g}, {figures['time_s']:.2f} s)")
    if not abs(volume - expected) <= VOLUMETRIC_RELATIVE * abs(expected) + 3 * error:
        failures.append(f"{name} --volumetric: {volume!r}, winding rule {expected!r} +- {error!r}")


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
        winding = (winding_volumes(vtkcsg, files, inputs, work, left)
                   if left in SELF_INTERSECTING else None)
        references = {"union": a + b, "difference": a - b, "intersection": a ^ b}
        for expression, operation in OPERATIONS:
            reference = references[operation]
            expected = reference.volume() if reference.status().name == "NoError" else float("nan")
            stats = os.path.join(work, f"{left}-{operation}.json")
            run = subprocess.run([vtkcsg, "boolean", "-e", expression, "-o",
                                  os.path.join(work, f"{left}-{operation}.vtp"), "--stats", stats,
                                  *files], capture_output=True, text=True)
            if run.returncode != 0:
                refused += 1
                print(f"{left:28} {operation:12} refused: {run.stderr.strip()[:140]}")
                if winding:
                    volumetric(vtkcsg, expression, SELF_INTERSECTING[left], files, work,
                               f"{left}-{operation}", winding[operation], failures)
                continue
            whole += 1
            if left in CROSSING_ITSELF:
                failures.append(f"{left} {operation}: a result for an input that crosses itself")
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
