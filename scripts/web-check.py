#!/usr/bin/env python3
"""Checks the page's test output (index.html?test=1, read by scripts/web-browser.py).

  scripts/web-check.py RESULT.json PHONG_BINARY WORK_DIR [--model-dir DIR]

For each technique the page drew through its menu:
- the canvas shows the sphere: every pixel within 0.9 of the sphere's projected radius of the
  centre differs from the background, every pixel beyond 1.1 of it (and each corner) is the
  background; the radius comes from the camera of the scene file, not from the renderer;
- switching the technique changed the image (every pair differs in over 1,000 pixels);
- the page's pixels equal `phong render` of the page's own scene file (linear 8-bit, no
  --srgb) within 1/255 in every channel of every pixel.
Prints one line per check; exit code 1 on the first failure.
"""
import argparse
import base64
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import zlib


def read_png(path):
    """(width, height, RGBA bytes) of an 8-bit, non-interlaced RGB or RGBA PNG."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and colour in (2, 6) and interlace == 0, f"{path}: unsupported PNG {header}"
    bpp = 4 if colour == 6 else 3
    raw, stride = zlib.decompress(idat), width * bpp
    out, prev = bytearray(), bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        if bpp == 4:
            out += line
        else:
            for i in range(0, stride, 3):
                out += line[i:i + 3] + b"\xff"
    return width, height, bytes(out)


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def projected_radius(scene, width, height):
    """Pixels from the image centre to the silhouette of the unit sphere at the origin."""
    cam = scene["camera"]
    d = math.dist(cam["eye"], cam["target"])
    half = math.radians(cam["fovy_deg"]) / 2
    return math.tan(math.asin(1.0 / d)) / math.tan(half) * height / 2


def check_sphere(name, rgba, width, height, scene):
    bg = tuple(round(255 * c) for c in scene["background"]) + (255,)
    r = projected_radius(scene, width, height)
    inside = outside = 0
    for y in range(height):
        for x in range(width):
            dist = math.hypot(x + 0.5 - width / 2, y + 0.5 - height / 2)
            px = tuple(rgba[4 * (y * width + x):4 * (y * width + x) + 4])
            if dist < 0.9 * r:
                inside += 1
                if px == bg:
                    fail(f"{name}: pixel ({x}, {y}) inside the sphere is background {bg}")
            elif dist > 1.1 * r:
                outside += 1
                if px != bg:
                    fail(f"{name}: pixel ({x}, {y}) outside the sphere is {px}, not background {bg}")
    print(f"ok: {name}: the sphere (radius {r:.1f} px): {inside} pixels inside all lit, "
          f"{outside} outside all background")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("result")
    ap.add_argument("phong")
    ap.add_argument("work")
    ap.add_argument("--model-dir", help="folder with the OBJ files the scenes name")
    ap.add_argument("--no-sphere", action="store_true", help="skip the sphere-outline check")
    args = ap.parse_args()
    page = json.load(open(args.result))
    names = ["flat", "gouraud", "phong", "phong-slerp"]
    images = []
    for res in page["results"]:
        name = f"{page['wasm']} {names[res['shading']]}"
        rgba, w, h = base64.b64decode(res["rgba"]), res["width"], res["height"]
        if len(rgba) != 4 * w * h:
            fail(f"{name}: {len(rgba)} bytes for {w}x{h}")
        scene = json.loads(res["scene"])
        if scene["shading"] != names[res["shading"]]:
            fail(f"{name}: the scene file says shading {scene['shading']}")
        if not args.no_sphere:
            check_sphere(name, rgba, w, h, scene)
        path = os.path.join(args.work, f"scene-{len(images)}.json")
        with open(path, "w") as fh:
            fh.write(res["scene"])
        if args.model_dir:
            for obj in os.listdir(args.model_dir):
                shutil.copy(os.path.join(args.model_dir, obj), args.work)
        png = os.path.join(args.work, f"cli-{len(images)}.png")
        run = subprocess.run([args.phong, "render", path, "-o", png], capture_output=True, text=True)
        if run.returncode != 0:
            fail(f"{name}: phong render {path} failed: {run.stderr.strip()}")
        cw, ch, cli = read_png(png)
        if (cw, ch) != (w, h):
            fail(f"{name}: phong render made {cw}x{ch}, the page {w}x{h}")
        worst = max(abs(a - b) for a, b in zip(rgba, cli))
        differing = sum(1 for i in range(0, len(cli), 4) if rgba[i:i + 4] != cli[i:i + 4])
        if worst > 1:
            fail(f"{name}: differs from phong render by {worst}/255 ({differing} pixels)")
        print(f"ok: {name}: equals phong render of its scene file within 1/255 "
              f"(max |d| {worst}/255, {differing} of {w * h} pixels differ)")
        images.append((name, rgba))
    for i in range(len(images)):
        for j in range(i + 1, len(images)):
            (a, pa), (b, pb) = images[i], images[j]
            n = sum(1 for k in range(0, len(pa), 4) if pa[k:k + 4] != pb[k:k + 4])
            if n <= 1000:
                fail(f"switching {a} -> {b} changed only {n} pixels")
            print(f"ok: switching {a} -> {b} changes {n} pixels")
    return 0


if __name__ == "__main__":
    sys.exit(main())
