#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Write a synthetic frame with lattice orientations, to try `demcp texture` (docs/texture.md).

The elements fill a cylinder of 5 mm diameter and 20 mm length along z, in the VTU layout that
`demcp run` writes (src/demcp/io/vtu_writer.hpp: binary, raw appended, UInt64 headers, no bonds),
with the fields radius, displacement (zero) and orientation (passive unit quaternions w, x, y, z,
w >= 0; crystal/orientation.hpp). Each --fibre UVW:FRACTION puts that fraction of the elements in a
<UVW> fibre along z (the crystal direction UVW along the sample z axis, turned about z at random),
tilted by a Gaussian of standard deviation --spread degrees; the rest are uniformly random.

    python3 scripts/texture_example_frame.py OUT.vtu [--elements N] [--seed S]
        [--fibre 111:0.4 --fibre 100:0.2] [--spread 8]

Exit code 2 (with a message) for a bad --fibre or fractions above 1.
"""
import argparse
import math
import os
import sys


def quaternion_of(np, R):
    """The unit quaternion (w, x, y, z), w >= 0, of the rotation matrix R (active; Shepperd's method)."""
    t = np.trace(R)
    if t > 0:
        w = math.sqrt(1 + t) / 2
        q = [w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w)]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1 + R[i, i] - R[j, j] - R[k, k]) * 2
        q = [0.0] * 4
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = s / 4
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    q = np.array(q) / np.linalg.norm(q)
    return -q if q[0] < 0 else q


def rotation(np, axis, angle):
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def taking(np, a, b):
    """A rotation taking the unit vector a to the unit vector b."""
    a, b = np.asarray(a, float) / np.linalg.norm(a), np.asarray(b, float) / np.linalg.norm(b)
    c = np.cross(a, b)
    if np.linalg.norm(c) < 1e-12:
        return np.eye(3) if a @ b > 0 else rotation(np, [1, 0, 0] if abs(a[0]) < 0.9 else [0, 1, 0], math.pi)
    return rotation(np, c, math.atan2(np.linalg.norm(c), a @ b))


def random_rotation(np, rng):
    """Uniform on SO(3): the normalised Gaussian quaternion."""
    v = rng.normal(size=4)
    w, x, y, z = v / np.linalg.norm(v)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def orientations(np, rng, n, fibres, spread):
    """Passive quaternions: g = R^T maps sample to crystal, so R takes the fibre direction to z."""
    q = []
    kinds = []
    for uvw, fraction in fibres:
        kinds += [uvw] * int(round(fraction * n))
    kinds += [None] * (n - len(kinds))
    for kind in kinds:
        if kind is None:
            R = random_rotation(np, rng)
        else:
            azimuth = rng.uniform(0, 2 * math.pi)
            tilt = rotation(np, [math.cos(azimuth), math.sin(azimuth), 0], rng.normal(0, spread))
            R = tilt @ rotation(np, [0, 0, 1], rng.uniform(0, 2 * math.pi)) @ taking(np, kind, [0, 0, 1])
        q.append(quaternion_of(np, R))
    return np.array(q)


def write_vtu(np, path, xyz, fields):
    """The layout of demcp's vtu_writer with no bonds: vertex cells only, all arrays appended raw."""
    n = len(xyz)
    blocks = []
    header = ['<?xml version="1.0"?>',
              '<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">',
              "  <UnstructuredGrid>", f'    <Piece NumberOfPoints="{n}" NumberOfCells="{n}">', "      <PointData>"]
    offset = 0

    def tag(vtk_type, name, components, data):
        nonlocal offset
        header.append(f'        <DataArray type="{vtk_type}" Name="{name}" NumberOfComponents="{components}" '
                      f'format="appended" offset="{offset}"/>')
        raw = data.tobytes()
        blocks.append(np.uint64(len(raw)).tobytes() + raw)
        offset += 8 + len(raw)

    for name, values in fields.items():
        values = np.ascontiguousarray(values, dtype="<f8")
        tag("Float64", name, 1 if values.ndim == 1 else values.shape[1], values)
    header += ["      </PointData>", "      <CellData>", "      </CellData>", "      <Points>"]
    tag("Float64", "Points", 3, np.ascontiguousarray(xyz, dtype="<f8"))
    header += ["      </Points>", "      <Cells>"]
    tag("Int64", "connectivity", 1, np.arange(n, dtype="<i8"))
    tag("Int64", "offsets", 1, np.arange(1, n + 1, dtype="<i8"))
    tag("UInt8", "types", 1, np.ones(n, dtype="u1"))
    header += ["      </Cells>", "    </Piece>", "  </UnstructuredGrid>", '  <AppendedData encoding="raw">', "   _"]
    temp = f"{path}.tmp.{os.getpid()}"
    with open(temp, "wb") as f:
        f.write("\n".join(header).encode())
        for b in blocks:
            f.write(b)
        f.write(b"\n  </AppendedData>\n</VTKFile>\n")
    os.replace(temp, path)


def parse_fibre(text):
    try:
        uvw, fraction = text.split(":")
        direction = [int(c) for c in uvw]  # three digits: 111, 100, 112, ...
        if len(direction) != 3 or not any(direction):
            raise ValueError
        return direction, float(fraction)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--fibre {text}: expected UVW:FRACTION, e.g. 111:0.4") from None


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", help="VTU to write")
    p.add_argument("--elements", type=int, default=5000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--fibre", type=parse_fibre, action="append", default=[], help="UVW:FRACTION (repeatable)")
    p.add_argument("--spread", type=float, default=8.0, help="tilt of the fibres' axes, standard deviation (deg)")
    a = p.parse_args(argv)
    if a.elements < 1 or sum(f for _, f in a.fibre) > 1 or any(f < 0 for _, f in a.fibre):
        print("texture_example_frame.py: --elements must be positive and the fibre fractions in [0, 1] in all",
              file=sys.stderr)
        return 2
    import numpy as np

    rng = np.random.default_rng(a.seed)
    r, length = 2.5e-3, 20e-3
    radius = np.sqrt(rng.uniform(0, 1, a.elements)) * r
    angle = rng.uniform(0, 2 * math.pi, a.elements)
    z = rng.uniform(-length / 2, length / 2, a.elements)
    xyz = np.stack([radius * np.cos(angle), radius * np.sin(angle), z], 1)
    q = orientations(np, rng, a.elements, a.fibre, math.radians(a.spread))
    write_vtu(np, a.out, xyz, {"radius": np.full(a.elements, 1e-4), "displacement": np.zeros((a.elements, 3)),
                               "orientation": q})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
