#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""`vtkcsg mesh` against Debian's OpenSCAD on generated plates with drilled holes (issue 5)
and on the shared OpenSCAD models.

A program, not a test: for each plate it writes plate.scad, exports OpenSCAD's CSG tree
(`openscad -o plate.csg`, not timed), times OpenSCAD's own mesh (`openscad -o plate.stl`, its
CGAL path) and vtkCSG's (`vtkcsg mesh plate.csg`, the stats' time_s, file I/O excluded), checks
the two volumes against each other and prints time ratios and peak memory of each child.
Then the same for every `.csg` under --models (default /work/shared/data/scad; skipped when
absent) that vtkcsg imports (files with constructs it rejects, such as text, are counted and
skipped); OpenSCAD reads the .csg directly and runs under --model-timeout (4 minutes, the
issue's bound). Ratios use vtkcsg's time_s and, as a user sees it, its whole cold process.
Usage: openscad_benchmark.py [--vtkcsg build/bin/vtkcsg] [--timeout S] [--models DIR]
                             [--model-timeout S] [HOLES...]
"""
import argparse
import json
import math
import os
import resource
import shutil
import struct
import subprocess
import sys
import tempfile
import time

# Issue 13: OpenSCAD writes float32 STL, so volumes agree to about 1e-4; the time ratio's
# geometric mean over the models both mesh should be at least 50.
VOLUME_AGREEMENT = 1e-4
TARGET_RATIO = 50


def plate_layout(holes):
    """Hole centres and radius and the cubes' corners of a plate, as the .csg export has them:
    the .scad's 4 decimals, then OpenSCAD's 6 significant digits."""
    side = max(1, int(holes ** 0.5 + 0.999))
    pitch = 190.0 / side

    def exported(value):
        return float(f"{round(value, 4):.6g}")
    centres = [(exported(5 + pitch * (k % side + 0.5)), exported(5 + pitch * (k // side + 0.5)))
               for k in range(holes)]
    cubes = [(15 + 17 * k, exported(12 + 3.3 * k)) for k in range(10)]
    return centres, exported(0.3 * pitch), cubes


def plate_scad(holes):
    """A 200 x 200 x 5 plate with `holes` drilled holes and ten cubes on top."""
    centres, radius, cubes = plate_layout(holes)
    lines = ["difference() {", "  cube([200, 200, 5]);"]
    for x, y in centres:
        lines.append(f"  translate([{x:.4f}, {y:.4f}, -1]) cylinder(r = {radius:.4f}, h = 7, $fn = 24);")
    lines.append("}")
    for x, y in cubes:
        lines.append(f"translate([{x}, {y}, 4]) cube([6, 6, 6]);")
    return "\n".join(lines) + "\n"


def plate_volume(holes):
    """Exact volume of the plate's polyhedron: the plate minus 24-gon prisms, plus the cubes
    less the 1-unit layer where they sink into the plate outside the holes."""
    centres, radius, cubes = plate_layout(holes)

    def area(polygon):
        return 0.5 * sum(a[0] * b[1] - a[1] * b[0] for a, b in zip(polygon, polygon[1:] + polygon[:1]))

    def clip(polygon, inside, cross):  # Sutherland-Hodgman against one half-plane
        out = []
        for a, b in zip(polygon, polygon[1:] + polygon[:1]):
            if inside(b):
                if not inside(a):
                    out.append(cross(a, b))
                out.append(b)
            elif inside(a):
                out.append(cross(a, b))
        return out

    def hole(x, y):
        return [(x + radius * math.cos(math.pi * k / 12), y + radius * math.sin(math.pi * k / 12))
                for k in range(24)]

    def in_square(polygon, x0, y0, size):
        for axis, bound, keep_below in ((0, x0, False), (0, x0 + size, True), (1, y0, False),
                                        (1, y0 + size, True)):
            def inside(p, axis=axis, bound=bound, keep_below=keep_below):
                return p[axis] <= bound if keep_below else p[axis] >= bound

            def cross(a, b, axis=axis, bound=bound):
                t = (bound - a[axis]) / (b[axis] - a[axis])
                return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
            polygon = clip(polygon, inside, cross)
            if not polygon:
                return 0.0
        return area(polygon)

    holes_area = sum(area(hole(x, y)) for x, y in centres)
    volume = 200.0 * 200 * 5 - 5 * holes_area + 10 * 6.0 ** 3
    for x0, y0 in cubes:
        volume -= 36 - sum(in_square(hole(x, y), x0, y0, 6) for x, y in centres)
    return volume


def stl_volume(path):
    """Volume enclosed by an STL (binary or ASCII), by the divergence theorem."""
    with open(path, "rb") as f:
        data = f.read()
    triangles = []
    if data[:5] != b"solid" or b"facet" not in data[:400]:
        count = struct.unpack("<I", data[80:84])[0]
        for k in range(count):
            v = struct.unpack("<12f", data[84 + 50 * k:84 + 50 * k + 48])
            triangles.append((v[3:6], v[6:9], v[9:12]))
    else:
        corners = [tuple(map(float, line.split()[1:4])) for line in data.decode().splitlines()
                   if line.strip().startswith("vertex")]
        triangles = [corners[k:k + 3] for k in range(0, len(corners), 3)]
    volume = 0.0
    for a, b, c in triangles:
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                   + a[2] * (b[0] * c[1] - b[1] * c[0]))
    return volume / 6.0, len(triangles)


def run(command, timeout):
    """Seconds, return code and the child's peak memory (MiB); None seconds on a timeout."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    start = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, -1, 0.0, ""
    seconds = time.perf_counter() - start
    peak = max(before, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss) / 1024.0
    return seconds, done.returncode, peak, done.stdout + done.stderr


def mesh_with_vtkcsg(vtkcsg, csg, mesh, stats, timeout, process=None):
    """(seconds of vtkcsg's own timing, volume, message); seconds None when it failed. With
    `process` (a list), the cold process's seconds are appended to it."""
    seconds, code, _, output = run([vtkcsg, "mesh", csg, "-o", mesh, "--stats", stats], timeout)
    if seconds is None:
        return None, None, "timeout"
    if code != 0:
        return None, None, output.strip().splitlines()[-1] if output.strip() else f"exit {code}"
    if process is not None:
        process.append(seconds)
    with open(stats) as f:
        figures = json.load(f)
    return figures["time_s"], figures["volume"], ""


def geometric_mean(values):
    return 2 ** (sum(math.log2(v) for v in values) / len(values))


def benchmark_models(args, work):
    """vtkcsg and OpenSCAD on each shared .csg model that vtkcsg imports."""
    models = sorted(os.path.join(folder, name) for folder, _, names in os.walk(args.models)
                    for name in names if name.endswith(".csg"))
    print(f"\nshared OpenSCAD models under {args.models}: {len(models)} .csg files; "
          f"ratio = openscad / vtkcsg (its time_s; 'cold' = its whole process, file I/O "
          f"included); openscad limited to {args.model_timeout:.0f} s")
    print(f"{'model':<58} {'openscad s':>10} {'vtkcsg s':>9} {'ratio':>7} {'cold':>7} "
          f"{'volume openscad':>16} {'volume vtkcsg':>14} {'rel diff':>9}")
    rejected, failed, ratios, cold, agreeing, compared = 0, [], [], [], 0, 0
    for k, model in enumerate(models):
        name = os.path.relpath(model, args.models)
        mesh, stats, stl = (os.path.join(work, f"model{k}.{e}") for e in ("vtkcsg.stl", "json", "stl"))
        process = []
        ours, ours_volume, message = mesh_with_vtkcsg(args.vtkcsg, model, mesh, stats, args.timeout,
                                                      process)
        if ours is None and "line " in message:  # a construct the importer rejects
            rejected += 1
            continue
        if ours is None:
            failed.append(name)
            print(f"{name:<58} vtkcsg failed: {message[:80]}")
            continue
        theirs, code, _, _ = run(["openscad", "-o", stl, model], args.model_timeout)
        if theirs is None or code != 0 or not os.path.exists(stl):
            status = "timeout" if theirs is None else "failed"
            print(f"{name:<58} {status:>10} {ours:>9.3f} {'-':>7} {'-':>16} {ours_volume:>14.6g}")
            continue
        their_volume, _ = stl_volume(stl)
        os.remove(stl)
        ratio = theirs / max(ours, 1e-6)
        ratios.append(ratio)
        cold.append(theirs / process[0])
        difference = abs(ours_volume - their_volume) / max(abs(their_volume), 1e-12)
        compared += 1
        agreeing += difference <= VOLUME_AGREEMENT
        print(f"{name:<58} {theirs:>10.2f} {ours:>9.3f} {ratio:>7.1f} {cold[-1]:>7.1f} "
              f"{their_volume:>16.6g} {ours_volume:>14.6g} {difference:>9.1e}"
              + ("" if difference <= VOLUME_AGREEMENT else "  VOLUMES DIFFER"))
        sys.stdout.flush()
    if ratios:
        print(f"{len(ratios)} models timed on both, time ratio geometric mean "
              f"{geometric_mean(ratios):.1f} (cold process {geometric_mean(cold):.1f}; issue 13: at "
              f"least {TARGET_RATIO:.0f}), median {sorted(ratios)[len(ratios) // 2]:.1f}; volumes "
              f"within {VOLUME_AGREEMENT:g}: {agreeing} of {compared}")
    print(f"{rejected} models use constructs vtkcsg rejects; {len(failed)} failed in vtkcsg"
          + (": " + ", ".join(failed) if failed else ""))


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    parser = argparse.ArgumentParser()
    parser.add_argument("--vtkcsg", default=os.path.join(root, "build", "bin", "vtkcsg"))
    parser.add_argument("--timeout", type=float, default=300)
    parser.add_argument("--models", default="/work/shared/data/scad")
    parser.add_argument("--model-timeout", type=float, default=240)
    parser.add_argument("holes", nargs="*", type=int, default=[20, 80, 1000])
    args = parser.parse_args()
    if not shutil.which("openscad"):
        sys.exit("openscad is not installed (apt-get install openscad)")
    print("plate 200x200x5 minus N holes ($fn = 24) plus 10 cubes; ratio = openscad / vtkcsg; "
          "exact = the polyhedron's analytic volume")
    print(f"{'holes':>6} {'openscad s':>11} {'vtkcsg s':>9} {'ratio':>8} {'volume openscad':>16} "
          f"{'volume vtkcsg':>14} {'rel diff':>9} {'vtkcsg-exact':>13} {'MiB openscad':>13}")
    with tempfile.TemporaryDirectory() as work:
        for holes in args.holes:
            scad = os.path.join(work, f"plate{holes}.scad")
            with open(scad, "w") as f:
                f.write(plate_scad(holes))
            csg, stl, mesh, stats = (os.path.join(work, f"plate{holes}.{e}") for e in
                                     ("csg", "stl", "vtkcsg.stl", "json"))
            subprocess.run(["openscad", "-o", csg, scad], capture_output=True, check=True)
            ours, ours_volume, message = mesh_with_vtkcsg(args.vtkcsg, csg, mesh, stats, args.timeout)
            if ours is None:
                print(f"{holes:>6} vtkcsg failed: {message[:80]}")
                continue
            exact = plate_volume(holes)
            off = abs(ours_volume - exact) / exact
            theirs, code, peak, _ = run(["openscad", "-o", stl, scad], args.timeout)
            if theirs is None or code != 0:
                print(f"{holes:>6} {'>' + str(int(args.timeout)):>11} {ours:>9.3f} "
                      f"{'>' + format(args.timeout / ours, '.0f'):>8} {'-':>16} {ours_volume:>14.3f} "
                      f"{'-':>9} {off:>13.1e}")
                continue
            their_volume, _ = stl_volume(stl)
            print(f"{holes:>6} {theirs:>11.2f} {ours:>9.3f} {theirs / ours:>8.0f} "
                  f"{their_volume:>16.3f} {ours_volume:>14.3f} "
                  f"{abs(ours_volume - their_volume) / their_volume:>9.1e} {off:>13.1e} {peak:>13.0f}")
            sys.stdout.flush()
        if os.path.isdir(args.models):
            benchmark_models(args, work)
        else:
            print(f"\nno shared models at {args.models}: skipped")


if __name__ == "__main__":
    main()
