#!/usr/bin/env python3
"""Writes crates/phong-cli/scenes/part.obj: a turned part (a flange, a shaft and a 45°
chamfer) for the hard-edge figure (`phong edges`) and the crease scenes in scenes/.

The profile (r, y) below is revolved about the y axis in SEGMENTS steps; the two caps are
triangle fans around a centre vertex, every band between two rings is split into two
triangles per step. Consecutive bands share their ring, so the real edges (the rims, the
step, the chamfer) are edges of one connected mesh: smooth normals round them off, a crease
angle between 7.5° (the angle between neighbouring steps) and 45° (the chamfer) keeps them.
No vn, no smoothing groups, like an OBJ exported from a CAD tool without normals.
Every triangle is wound counter-clockwise seen from outside (checked below).

Usage: python3 scripts/make-part.py > crates/phong-cli/scenes/part.obj
"""
import math

SEGMENTS = 48
# Bottom centre, bottom rim, flange top rim, step, shaft top, chamfer end, top centre.
PROFILE = [(0.0, -0.5), (0.7, -0.5), (0.7, -0.25), (0.45, -0.25), (0.45, 0.35), (0.35, 0.45), (0.0, 0.45)]


def fmt(c):
    """Six decimals, no trailing zeros, no negative zero."""
    s = f"{round(c, 6) + 0.0:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("", "-0") else s


def main():
    verts, rings = [], []
    for r, y in PROFILE:
        if r == 0.0:
            verts.append((0.0, y, 0.0))
            rings.append([len(verts)] * SEGMENTS)
        else:
            ring = []
            for k in range(SEGMENTS):
                t = 2.0 * math.pi * k / SEGMENTS
                verts.append((r * math.cos(t), y, -r * math.sin(t)))
                ring.append(len(verts))
            rings.append(ring)
    faces = []
    for i in range(len(PROFILE) - 1):
        (r0, y0), (r1, y1) = PROFILE[i], PROFILE[i + 1]
        a, b = rings[i], rings[i + 1]
        for k in range(SEGMENTS):
            k1 = (k + 1) % SEGMENTS
            quad = [a[k], a[k1], b[k1], b[k]]
            tris = [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
            for tri in tris:
                if len(set(tri)) < 3:
                    continue  # the fan's collapsed half at a centre vertex
                # Outward normal of the profile segment at this step: (dy, -dr) in (r, y).
                t = 2.0 * math.pi * (k + 0.5) / SEGMENTS
                out = ((y1 - y0) * math.cos(t), -(r1 - r0), -(y1 - y0) * math.sin(t))
                p = [verts[j - 1] for j in tri]
                e1 = [p[1][c] - p[0][c] for c in range(3)]
                e2 = [p[2][c] - p[0][c] for c in range(3)]
                n = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
                if sum(n[c] * out[c] for c in range(3)) < 0:
                    tri = (tri[0], tri[2], tri[1])
                faces.append(tri)
    print("# A turned part: flange, shaft, 45° chamfer; made by scripts/make-part.py")
    print(f"# {len(verts)} vertices, {len(faces)} triangles, no vn, no smoothing groups")
    for v in verts:
        print("v " + " ".join(fmt(c) for c in v))
    for f in faces:
        print("f %d %d %d" % f)


main()
