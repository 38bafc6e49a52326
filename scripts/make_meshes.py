#!/usr/bin/env python3
"""Writes the meshes of the mesh scenes into scenes/meshes/ (standard library only).

  flag.obj          a 1.5 m x 1 m flag, 31 x 21 vertices, UVs; the scene pins its pole side by a box
  cape.obj          a cape: a strip wrapped half round a neck (0.14 m) and flaring to the shoulders
                    and hem (0.42 m), 1.1 m long, 33 x 23 vertices, UVs; the scene pins its collar
  tablecloth.gltf   a round tablecloth, 1.6 m across, in jittered concentric rings (a Delaunay-like
                    triangulation, valences 4 to 8), with a _PIN weight of 1 on the vertices over a
                    round table top of radius 0.45 m and 0 elsewhere: the scene pins by "weights"

Run from anywhere: python3 scripts/make_meshes.py. The output is the same bytes every time.

python3 scripts/make_meshes.py --bench OUTDIR writes the benchmark meshes instead (the bench build runs
it into its build folder, so that drape_curtain_bench and drape_peers read the same files):

  disc_50k.obj      an irregular disc, 2 m across, horizontal at y = 2 m: 129 jittered concentric rings
                    triangulated as the tablecloth (valences 4 to 8), 50,311 vertices, the outer ring
                    (774 vertices, at exactly 1 m from the centre) unjittered so that it can be pinned
  grid_256.obj      the 256 x 256 curtain of bench/curtain.h as a mesh: 2 m x 2 m in the plane z = 0,
                    top edge at y = 2 m, vertex (i, j) = j * 256 + i, two triangles per cell with the
                    diagonals alternating like a checkerboard, as the library triangulates its grids
"""

import base64
import json
import math
import os
import random
import struct
import sys

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "meshes")


def grid_triangles(nu, nv):
    """Two triangles per cell, diagonals alternating like a checkerboard, counter-clockwise."""
    triangles = []
    for j in range(nv - 1):
        for i in range(nu - 1):
            p00 = j * nu + i
            p10, p01, p11 = p00 + 1, p00 + nu, p00 + nu + 1
            if (i + j) % 2 == 0:
                triangles += [(p00, p10, p11), (p00, p11, p01)]
            else:
                triangles += [(p00, p10, p01), (p10, p11, p01)]
    return triangles


def write_obj(path, comment, positions, uvs, triangles):
    """An OBJ file; without UVs the faces name vertices only."""
    with open(path, "w", newline="\n") as f:
        f.write("# %s\n# written by scripts/make_meshes.py\n" % comment)
        for x, y, z in positions:
            f.write("v %.6f %.6f %.6f\n" % (x, y, z))
        for u, v in uvs:
            f.write("vt %.6f %.6f\n" % (u, v))
        for a, b, c in triangles:
            if uvs:
                f.write("f %d/%d %d/%d %d/%d\n" % (a + 1, a + 1, b + 1, b + 1, c + 1, c + 1))
            else:
                f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))


def flag():
    nu, nv, width, height = 31, 21, 1.5, 1.0
    positions, uvs = [], []
    for j in range(nv):
        for i in range(nu):
            u, v = i / (nu - 1), j / (nv - 1)
            positions.append((u * width, (1.0 - v) * height, 0.0))
            uvs.append((u, 1.0 - v))
    write_obj(os.path.join(OUT, "flag.obj"), "a 1.5 m x 1 m flag, its pole side at x = 0", positions, uvs,
              grid_triangles(nu, nv))


def cape():
    nu, nv, length = 33, 23, 1.1
    positions, uvs = [], []
    for j in range(nv):
        v = j / (nv - 1)
        radius = 0.14 + 0.28 * math.sqrt(v)  # a neck that flares to the shoulders and the hem
        for i in range(nu):
            u = i / (nu - 1)
            angle = math.radians(-95.0 + 190.0 * u)  # round the back, from one shoulder to the other
            positions.append((radius * math.sin(angle), -v * length, -radius * math.cos(angle)))
            uvs.append((u, 1.0 - v))
    write_obj(os.path.join(OUT, "cape.obj"), "a cape, its collar at y = 0 round the neck (the y axis)", positions,
              uvs, grid_triangles(nu, nv))


def disc(rings, radius, seed):
    """Concentric rings, ring r of 6 r vertices, jittered, triangulated by walking two rings by angle."""
    rng = random.Random(seed)
    tau = 2.0 * math.pi
    positions = [(0.0, 0.0)]
    angles = [[0.0]]
    starts = [0, 1]
    for r in range(1, rings + 1):
        count = 6 * r
        ring = []
        for k in range(count):
            jitter = (lambda: rng.uniform(-0.15, 0.15)) if r < rings else (lambda: 0.0)
            angle = (k + 0.5 * (r % 2) + jitter()) * tau / count
            distance = radius * (r + jitter()) / rings
            ring.append(angle)
            positions.append((distance * math.cos(angle), distance * math.sin(angle)))
        angles.append(ring)
        starts.append(starts[-1] + count)
    triangles = [(0, 1 + (k + 1) % 6, 1 + k) for k in range(6)]
    for r in range(1, rings):
        inner, outer = angles[r], angles[r + 1]
        ni, no = len(inner), len(outer)

        def angle_of(ring, k):
            return ring[k % len(ring)] + tau * (k // len(ring))

        i = o = 0
        while i < ni or o < no:
            a, b = starts[r] + i % ni, starts[r + 1] + o % no
            if o < no and (i >= ni or angle_of(outer, o + 1) < angle_of(inner, i + 1)):
                triangles.append((a, starts[r + 1] + (o + 1) % no, b))
                o += 1
            else:
                triangles.append((a, starts[r] + (i + 1) % ni, b))
                i += 1
    return positions, triangles


def tablecloth():
    flat, triangles = disc(24, 0.8, 2026)
    positions = [(x, 0.0, z) for x, z in flat]
    uvs = [(0.5 + x / 1.6, 0.5 + z / 1.6) for x, z in flat]
    pins = [1.0 if math.hypot(x, z) <= 0.45 else 0.0 for x, z in flat]
    indices = [index for triangle in triangles for index in triangle]
    blobs = [struct.pack("<%df" % (3 * len(positions)), *[c for p in positions for c in p]),
             struct.pack("<%df" % (2 * len(uvs)), *[c for uv in uvs for c in uv]),
             struct.pack("<%df" % len(pins), *pins),
             struct.pack("<%dI" % len(indices), *indices)]
    views, offset = [], 0
    for blob in blobs:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob)})
        offset += len(blob)
    data = b"".join(blobs)
    xs, zs = [p[0] for p in positions], [p[2] for p in positions]
    document = {
        "asset": {"version": "2.0", "generator": "drape scripts/make_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "tablecloth"}],
        "meshes": [{"name": "tablecloth", "primitives": [{
            "attributes": {"POSITION": 0, "TEXCOORD_0": 1, "_PIN": 2}, "indices": 3, "mode": 4}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [min(xs), 0.0, min(zs)], "max": [max(xs), 0.0, max(zs)]},
            {"bufferView": 1, "componentType": 5126, "count": len(uvs), "type": "VEC2"},
            {"bufferView": 2, "componentType": 5126, "count": len(pins), "type": "SCALAR"},
            {"bufferView": 3, "componentType": 5125, "count": len(indices), "type": "SCALAR"},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    }
    with open(os.path.join(OUT, "tablecloth.gltf"), "w", newline="\n") as f:
        json.dump(document, f, indent=1)
        f.write("\n")


def bench_disc(out):
    """The irregular disc of the benchmarks: 1 + 3 * 129 * 130 = 50,311 vertices."""
    flat, triangles = disc(129, 1.0, 11)
    write_obj(os.path.join(out, "disc_50k.obj"),
              "an irregular disc, 2 m across at y = 2, 129 rings, 50311 vertices; the rim is the outer ring",
              [(x, 2.0, z) for x, z in flat], [], triangles)


def bench_grid(out):
    """The 256 x 256 curtain as a mesh, vertex (i, j) at (-1 + 2 i / 255, 2 - 2 j / 255, 0)."""
    n, size, top = 256, 2.0, 2.0
    positions = [(-0.5 * size + size * i / (n - 1), top - size * j / (n - 1), 0.0) for j in range(n) for i in range(n)]
    write_obj(os.path.join(out, "grid_256.obj"), "the 256 x 256 curtain, 2 m x 2 m, top edge at y = 2, z = 0",
              positions, [], grid_triangles(n, n))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--bench":
        os.makedirs(sys.argv[2], exist_ok=True)
        bench_disc(sys.argv[2])
        bench_grid(sys.argv[2])
    elif len(sys.argv) == 1:
        os.makedirs(OUT, exist_ok=True)
        flag()
        cape()
        tablecloth()
    else:
        sys.exit("usage: make_meshes.py [--bench OUTDIR]")
