#!/usr/bin/env python3
"""A second, independent reader of bhadyn's .glb (glTF 2.0 binary), with python's json and struct
only (docs/validation.md, "3D scene"): runs `bhadyn export-3d ... --json -`, then parses the file's
container, JSON chunk and binary chunk and checks them against the export's own summary.

usage: read_glb.py BHADYN OUT.glb EXPECT_FRAMES -- export-3d arguments (without -o and --json)
Exit 0 when every check holds, 1 with the failed checks printed."""

import json
import math
import struct
import subprocess
import sys

COMPONENTS = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}
FORMATS = {5126: ("f", 4), 5125: ("I", 4), 5123: ("H", 2), 5121: ("B", 1)}


def read_accessor(doc, binary, index):
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    code, size = FORMATS[acc["componentType"]]
    width = COMPONENTS[acc["type"]]
    stride = view.get("byteStride", size * width)
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    out = []
    for k in range(acc["count"]):
        out.append(struct.unpack_from("<" + code * width, binary, start + k * stride))
    return acc, out


def main():
    bhadyn, path, frames = sys.argv[1], sys.argv[2], int(sys.argv[3])
    args = sys.argv[sys.argv.index("--") + 1:]
    run = subprocess.run([bhadyn] + args + ["-o", path, "--json", "-"], capture_output=True,
                         text=True, check=False)
    if run.returncode != 0:
        print("bhadyn failed:", run.returncode, run.stderr)
        return 1
    summary = json.loads(run.stdout)
    data = open(path, "rb").read()
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    magic, version, length = struct.unpack_from("<4sII", data, 0)
    check(magic == b"glTF" and version == 2, "header: %r version %d" % (magic, version))
    check(length == len(data), "length %d, file %d bytes" % (length, len(data)))
    json_length, json_type = struct.unpack_from("<I4s", data, 12)
    check(json_type == b"JSON", "first chunk %r" % json_type)
    doc = json.loads(data[20:20 + json_length])
    bin_start = 20 + json_length
    bin_length, bin_type = struct.unpack_from("<I4s", data, bin_start)
    check(bin_type == b"BIN\x00", "second chunk %r" % bin_type)
    binary = data[bin_start + 8:bin_start + 8 + bin_length]

    vertices = triangles = 0
    morphed = 0
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    for mesh in doc["meshes"]:
        for prim in mesh["primitives"]:
            acc, positions = read_accessor(doc, binary, prim["attributes"]["POSITION"])
            vertices += len(positions)
            for axis in range(3):
                values = [p[axis] for p in positions]
                lo[axis] = min(lo[axis], min(values))
                hi[axis] = max(hi[axis], max(values))
                if "min" in acc:
                    check(abs(acc["min"][axis] - min(values)) <= 1e-6 * (1 + abs(min(values))),
                          "accessor min of %s" % mesh.get("name"))
            colours = prim["attributes"].get("COLOR_0")
            check(colours is not None, "no COLOR_0 on %s" % mesh.get("name"))
            if colours is not None:
                check(doc["accessors"][colours]["count"] == len(positions),
                      "COLOR_0 count on %s" % mesh.get("name"))
            _, indices = read_accessor(doc, binary, prim["indices"])
            check(len(indices) % 3 == 0, "indices of %s not triangles" % mesh.get("name"))
            check(max(i[0] for i in indices) < len(positions), "index out of range")
            triangles += len(indices) // 3
            targets = prim.get("targets", [])
            if targets:
                morphed += 1
                check(len(targets) == frames, "%d targets on %s" % (len(targets), mesh.get("name")))
    check(vertices == summary["vertices"], "vertices %d, bhadyn says %d" % (vertices, summary["vertices"]))
    check(triangles == summary["triangles"],
          "triangles %d, bhadyn says %d" % (triangles, summary["triangles"]))
    check((morphed > 0) == (frames > 1), "%d morphed meshes for %d frames" % (morphed, frames))

    names = [n.get("name", "") for n in doc["nodes"]]
    root = doc["nodes"][doc["scenes"][doc.get("scene", 0)]["nodes"][0]]
    check(root.get("name", "").startswith("bhadyn | state: "), "root name %r" % root.get("name"))
    check("radial exaggeration" in root.get("name", ""), "no exaggeration in the root name")
    check(any(n.startswith("01 bit: ") for n in names), "no '01 bit: ...' node")
    check(any(n == "wellbore" for n in names), "no wellbore node")
    child_count = len(root.get("children", []))
    check(child_count == summary["nodes"], "root has %d children, bhadyn says %d nodes"
          % (child_count, summary["nodes"]))

    print("glb: %d nodes, %d meshes, %d vertices, %d triangles, %d morphed meshes, "
          "extent N %.3f..%.3f E %.3f..%.3f TVD %.3f..%.3f m"
          % (len(names), len(doc["meshes"]), vertices, triangles, morphed, lo[0], hi[0], lo[1],
             hi[1], lo[2], hi[2]))
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
