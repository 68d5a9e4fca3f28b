#!/usr/bin/env python3
"""Mutation fuzzing of vtkcsg from outside: malformed files and expressions must be refused.

Writes small valid seeds (a cube in every mesh format the CLI reads, ascii and binary
where both exist, a scene in both scene formats, a camera file, a point cloud in the three
kinds of PCD that crop reads against the cube), mutates them (truncation,
flipped and stray bytes, forged counts, repeated chunks) and runs the CLI on each mutant.
Every run must end in one of two ways: exit status 0 with the output written, or exit
status 1 with one error line on stderr and no output. A signal, a hang, another status,
a refusal without a message or an output written beside an error is a failure.

usage: mutate_inputs.py VTKCSG WORKDIR [--views DIR] [--cases N] [--seed S] [--keep DIR]

--views names a folder of silhouette images with their cameras.json (Data/VisualHull/sphere8):
its camera file, the same cameras as a Middlebury _par.txt, and its first image are seeds too.
"""

import argparse
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys

CUBE_POINTS = [(x, y, z) for z in (0.0, 1.0) for y in (0.0, 1.0) for x in (0.0, 1.0)]
CUBE_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
CUBE_TRIANGLES = [t for q in CUBE_QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
HANG_SECONDS = 20


def ply_ascii():
    lines = ["ply", "format ascii 1.0", "comment a unit cube",
             "element vertex %d" % len(CUBE_POINTS),
             "property float x", "property float y", "property float z",
             "element face %d" % len(CUBE_QUADS),
             "property list uchar int vertex_indices", "end_header"]
    lines += ["%g %g %g" % p for p in CUBE_POINTS]
    lines += ["4 %d %d %d %d" % q for q in CUBE_QUADS]
    return ("\n".join(lines) + "\n").encode()


def ply_binary(endian):
    name = {"<": "binary_little_endian", ">": "binary_big_endian"}[endian]
    header = ("ply\nformat %s 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
              "property double z\nelement face %d\nproperty list uchar int vertex_indices\n"
              "end_header\n" % (name, len(CUBE_POINTS), len(CUBE_TRIANGLES))).encode()
    body = b"".join(struct.pack(endian + "3d", *p) for p in CUBE_POINTS)
    body += b"".join(struct.pack(endian + "B3i", 3, *t) for t in CUBE_TRIANGLES)
    return header + body


def triangle_normal(t):
    a, b, c = (CUBE_POINTS[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def stl_ascii():
    out = ["solid cube"]
    for t in CUBE_TRIANGLES:
        out.append(" facet normal %g %g %g" % triangle_normal(t))
        out.append("  outer loop")
        out += ["   vertex %g %g %g" % CUBE_POINTS[i] for i in t]
        out += ["  endloop", " endfacet"]
    out.append("endsolid cube")
    return ("\n".join(out) + "\n").encode()


def stl_binary():
    data = b"binary cube".ljust(80, b" ") + struct.pack("<I", len(CUBE_TRIANGLES))
    for t in CUBE_TRIANGLES:
        data += struct.pack("<3f", *triangle_normal(t))
        data += b"".join(struct.pack("<3f", *CUBE_POINTS[i]) for i in t) + b"\0\0"
    return data


def obj():
    lines = ["# a unit cube"] + ["v %g %g %g" % p for p in CUBE_POINTS]
    lines += ["f " + " ".join(str(i + 1) for i in q) for q in CUBE_QUADS]
    return ("\n".join(lines) + "\n").encode()


def off():
    lines = ["OFF", "%d %d 0" % (len(CUBE_POINTS), len(CUBE_QUADS))]
    lines += ["%g %g %g" % p for p in CUBE_POINTS]
    lines += ["4 %d %d %d %d" % q for q in CUBE_QUADS]
    return ("\n".join(lines) + "\n").encode()


def vtp():
    points = " ".join("%g %g %g" % p for p in CUBE_POINTS)
    connectivity = " ".join(" ".join(str(i) for i in q) for q in CUBE_QUADS)
    offsets = " ".join(str(4 * (k + 1)) for k in range(len(CUBE_QUADS)))
    return ('<?xml version="1.0"?>\n'
            '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">\n'
            ' <PolyData>\n  <Piece NumberOfPoints="8" NumberOfPolys="6">\n'
            '   <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">'
            '%s</DataArray></Points>\n'
            '   <Polys>\n'
            '    <DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>\n'
            '    <DataArray type="Int64" Name="offsets" format="ascii">%s</DataArray>\n'
            '   </Polys>\n  </Piece>\n </PolyData>\n</VTKFile>\n'
            % (points, connectivity, offsets)).encode()


def scene_json():
    return (b'{"format": "vtkcsg-scene", "version": 1,\n'
            b' "primitives": [{"type": "box", "min": [0, 0, 0], "max": [2, 2, 2]},\n'
            b'  {"type": "sphere", "center": [2, 2, 2], "radius": 1.2}],\n'
            b' "nodes": [{"prim": 0}, {"prim": 1}, {"op": "difference", "children": [0, 1]}],\n'
            b' "root": 2}\n')


def scene_openscad():
    return (b"difference() {\n  cube(size = [2, 2, 2], center = true);\n"
            b"  multmatrix([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, 0, 1]]) {\n"
            b"    sphere($fn = 16, $fa = 12, $fs = 2, r = 1.2);\n  }\n}\n")


def cloud_pcd(data):
    """The cube's corners, inside and on the cube, with an rgb field, as PCL writes them."""
    points = [(0.25 + 0.5 * x, 0.25 + 0.5 * y, 0.25 + 0.5 * z, 0x10203 * (i + 1))
              for i, (x, y, z) in enumerate(CUBE_POINTS)]
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
              "SIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH %d\nHEIGHT 1\n"
              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n"
              % (len(points), len(points), data)).encode()
    if data == "ascii":
        return header + "".join("%g %g %g %d\n" % p for p in points).encode()
    if data == "binary":
        return header + b"".join(struct.pack("<3fI", *p) for p in points)
    # Field by field, then LZF with literal runs only (a control byte below 32: run length - 1).
    raw = b"".join(struct.pack("<f" if k < 3 else "<I", p[k]) for k in range(4) for p in points)
    runs = [raw[i:i + 32] for i in range(0, len(raw), 32)]
    packed = b"".join(bytes([len(run) - 1]) + run for run in runs)
    return header + struct.pack("<II", len(packed), len(raw)) + packed


SEEDS = {
    "cloud-ascii.pcd": cloud_pcd("ascii"),
    "cloud-binary.pcd": cloud_pcd("binary"),
    "cloud-compressed.pcd": cloud_pcd("binary_compressed"),
    "cube-ascii.ply": ply_ascii(),
    "cube-le.ply": ply_binary("<"),
    "cube-be.ply": ply_binary(">"),
    "cube-ascii.stl": stl_ascii(),
    "cube-binary.stl": stl_binary(),
    "cube.obj": obj(),
    "cube.off": off(),
    "cube.vtp": vtp(),
    "scene.csg.json": scene_json(),
    "scene.csg": scene_openscad(),
}

def add_view_seeds(views, workdir):
    """Seeds of the visual hull's inputs; the images are copied beside the mutants."""
    with open(os.path.join(views, "cameras.json"), "rb") as f:
        cameras = f.read()
    rows = ["%d" % len(json.loads(cameras))]
    for camera in json.loads(cameras):
        numbers = camera["K"] + camera["R"] + camera["t"]
        rows.append(camera["image"] + " " + " ".join(repr(float(x)) for x in numbers))
    SEEDS["cameras.json"] = cameras
    SEEDS["cameras_par.txt"] = ("\n".join(rows) + "\n").encode()
    first = json.loads(cameras)[0]["image"]
    for camera in json.loads(cameras):
        shutil.copy(os.path.join(views, camera["image"]), workdir)
    with open(os.path.join(views, first), "rb") as f:
        SEEDS["view-" + first] = f.read()


NUMBER = re.compile(rb"-?\d+(\.\d+)?")
FORGED = [b"0", b"-1", b"7", b"99999999", b"2147483647", b"4294967295", b"-2147483648",
          b"1e308", b"nan", b"inf", b"18446744073709551615", b""]


def mutate(data, rng):
    data = bytearray(data)
    kind = rng.randrange(7)
    if kind == 0 and len(data) > 1:  # truncated
        del data[rng.randrange(1, len(data)):]
    elif kind == 1:  # flipped bytes
        for _ in range(rng.randint(1, 8)):
            data[rng.randrange(len(data))] = rng.randrange(256)
    elif kind == 2:  # stray bytes
        at = rng.randrange(len(data) + 1)
        data[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
    elif kind == 3:  # a forged number, in the header half the time
        limit = min(len(data), 400) if rng.random() < 0.5 else len(data)
        numbers = [m for m in NUMBER.finditer(bytes(data)) if m.start() < limit]
        if numbers:
            m = rng.choice(numbers)
            data[m.start():m.end()] = rng.choice(FORGED)
    elif kind == 4:  # a forged binary word (binary counts and indices)
        if len(data) >= 4:
            at = rng.randrange(len(data) - 3)
            data[at:at + 4] = struct.pack("<i", rng.choice([-1, 0, 255, 1 << 20, 0x7FFFFFFF]))
    elif kind == 5:  # a chunk repeated or removed
        a = rng.randrange(len(data))
        b = min(len(data), a + rng.randint(1, 64))
        if rng.random() < 0.5:
            data[b:b] = data[a:b]
        else:
            del data[a:b]
    else:  # a line removed or doubled
        lines = bytes(data).split(b"\n")
        i = rng.randrange(len(lines))
        lines[i:i + 1] = [] if rng.random() < 0.5 else [lines[i], lines[i]]
        data = bytearray(b"\n".join(lines))
    return bytes(data)


def command(vtkcsg, name, path, output, cube):
    workdir = os.path.dirname(path)
    if name.startswith("view-"):  # the mutant replaces the first view's image
        cameras = os.path.join(workdir, "cameras-of-mutant.json")
        with open(os.path.join(workdir, "mutant-cameras.json.seed"), "rb") as f:
            views = json.loads(f.read())
        views[0]["image"] = os.path.basename(path)
        with open(cameras, "w") as f:
            json.dump(views, f)
        return visual_hull(vtkcsg, workdir, cameras, output)
    if name.startswith("cameras"):
        return visual_hull(vtkcsg, workdir, path, output)
    if name.endswith((".csg", ".csg.json")):
        return [vtkcsg, "mesh", path, "-o", output, "--resolution", "8"]
    if name.startswith("cloud"):
        return [vtkcsg, "crop", cube, "--points", path, "-o", cloud_output(output)]
    return [vtkcsg, "boolean", "-e", "0 - 1", "-o", output, path, cube]


def cloud_output(output):
    """Where crop writes: a cloud beside the meshes' output."""
    return os.path.splitext(output)[0] + ".pcd"


def visual_hull(vtkcsg, images, cameras, output):
    return [vtkcsg, "visualhull", "--images", images, "--cameras", cameras, "-o", output,
            "--near", "3", "--far", "8"]


def expression_mutant(rng):
    atoms = ["0", "1", "union", "intersection", "(", ")", "-", "|", "&", "^", "..", ",",
             "min2", "99", "-1", "(0..1)", " ", "!", "~", "999999999999", "union(0..", "\0"]
    return "".join(rng.choice(atoms) for _ in range(rng.randint(1, 12)))


def judge(run, output):
    """None when the run ended as allowed, otherwise what went wrong."""
    written = os.path.exists(output)
    errors = [line for line in run.stderr.decode(errors="replace").split("\n") if line.strip()]
    if run.returncode < 0:
        return "killed by signal %d" % -run.returncode
    if run.returncode == 0:
        return None if written else "exit status 0 without an output"
    if run.returncode != 1:
        return "exit status %d" % run.returncode
    if written:
        return "an output written beside the error"
    if len(errors) != 1:
        return "%d error lines instead of one" % len(errors)
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vtkcsg")
    parser.add_argument("workdir")
    parser.add_argument("--views")
    parser.add_argument("--cases", type=int, default=300)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--keep", help="folder the failing inputs are copied to")
    args = parser.parse_args()

    rng = random.Random(args.seed)
    os.makedirs(args.workdir, exist_ok=True)
    if args.views:
        add_view_seeds(args.views, args.workdir)
        with open(os.path.join(args.workdir, "mutant-cameras.json.seed"), "wb") as f:
            f.write(SEEDS["cameras.json"])
    cube = os.path.join(args.workdir, "cube.off")
    with open(cube, "wb") as f:
        f.write(SEEDS["cube.off"])
    output = os.path.join(args.workdir, "out.ply")
    env = dict(os.environ, VTKCSG_NO_DISPLAY="1")

    failures, outcomes = [], {"accepted": 0, "refused": 0}
    names = sorted(SEEDS)
    for case in range(args.cases):
        for written in (output, cloud_output(output)):
            if os.path.exists(written):
                os.remove(written)
        if case % 10 == 9 and case >= len(names):
            name = "expression"
            expression = expression_mutant(rng)
            argv = [args.vtkcsg, "boolean", "-e", expression.replace("\0", ""), "-o", output,
                    cube, cube]
            path = None
        else:
            name = names[case % len(names)] if case < len(names) else rng.choice(names)
            path = os.path.join(args.workdir, "mutant-" + name)
            with open(path, "wb") as f:
                f.write(SEEDS[name] if case < len(names) else mutate(SEEDS[name], rng))
            argv = command(args.vtkcsg, name, path, output, cube)
        try:
            run = subprocess.run(argv, stdin=subprocess.DEVNULL, capture_output=True,
                                 timeout=HANG_SECONDS, env=env)
            problem = judge(run, cloud_output(output) if name.startswith("cloud") else output)
            if case < len(names) and run.returncode != 0:
                problem = "the valid seed was refused: " + run.stderr.decode(errors="replace")
        except subprocess.TimeoutExpired:
            problem = "no answer within %d s" % HANG_SECONDS
            run = None
        if problem:
            failures.append((case, name, problem))
            if args.keep and path:
                os.makedirs(args.keep, exist_ok=True)
                shutil.copy(path, os.path.join(args.keep, "case%04d-%s" % (case, name)))
        elif run is not None:
            outcomes["accepted" if run.returncode == 0 else "refused"] += 1

    for case, name, problem in failures:
        print("case %d (%s): %s" % (case, name, problem))
    print("%d passed, %d failed (%d accepted, %d refused with one line)"
          % (args.cases - len(failures), len(failures), outcomes["accepted"], outcomes["refused"]))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
