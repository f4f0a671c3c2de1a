# SPDX-License-Identifier: MIT
"""Read the VTU frames demcp writes (src/demcp/io/vtu_writer.hpp) into numpy arrays.

Only that layout: binary, raw appended data, header_type UInt64, little endian, the points' vertex
cells first and then the bonds as lines. read_vtu(path) returns a Frame with
points (n, 3), point_fields {name: (n,) or (n, c)}, lines (m, 2) and cell_fields (per line).
Raises InputError with the path in the message for anything else.
"""
import re

import numpy as np
from plot_stress_strain import InputError  # one error type for the scripts' bad input (exit 2)

TYPES = {"Float64": "<f8", "Int32": "<i4", "Int64": "<i8", "UInt8": "u1"}


class Frame:
    def __init__(self, points, point_fields, lines, cell_fields):
        self.points = points
        self.point_fields = point_fields
        self.lines = lines
        self.cell_fields = cell_fields


def _attr(tag, name):
    m = re.search(r'\s%s="([^"]*)"' % name, tag)
    return m.group(1) if m else None


def read_vtu(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    marker = data.find(b'<AppendedData encoding="raw">')
    start = data.find(b"_", marker) + 1 if marker >= 0 else -1
    header = data[:marker].decode("utf-8", "replace") if marker >= 0 else ""
    if marker < 0 or start <= 0 or 'type="UnstructuredGrid"' not in header or 'header_type="UInt64"' not in header:
        raise InputError(f"{path}: not a VTU frame written by demcp")
    piece = re.search(r"<Piece [^>]*>", header)
    if not piece:
        raise InputError(f"{path}: no <Piece>")
    n_points = int(_attr(piece.group(0), "NumberOfPoints"))
    n_cells = int(_attr(piece.group(0), "NumberOfCells"))

    def block(tag):
        dtype = TYPES.get(_attr(tag, "type"))
        if dtype is None:
            raise InputError(f"{path}: unexpected array type in {tag}")
        at = start + int(_attr(tag, "offset"))
        if at + 8 > len(data):
            raise InputError(f"{path}: truncated")
        nbytes = int(np.frombuffer(data, "<u8", 1, at)[0])
        if at + 8 + nbytes > len(data):
            raise InputError(f"{path}: truncated")
        values = np.frombuffer(data, dtype, nbytes // np.dtype(dtype).itemsize, at + 8)
        components = int(_attr(tag, "NumberOfComponents") or 1)
        return values.reshape(-1, components) if components > 1 else values

    sections = {}
    for name in ("PointData", "CellData", "Points", "Cells"):
        m = re.search(r"<%s>(.*?)</%s>" % (name, name), header, re.S)
        sections[name] = re.findall(r"<DataArray [^>]*>", m.group(1)) if m else []
    point_fields = {_attr(t, "Name"): block(t) for t in sections["PointData"]}
    # Cell arrays cover the vertex cells first: keep the lines' values.
    cell_fields = {_attr(t, "Name"): block(t)[n_points:] for t in sections["CellData"]}
    if len(sections["Points"]) != 1:
        raise InputError(f"{path}: no Points array")
    points = block(sections["Points"][0])
    cells = {_attr(t, "Name"): block(t) for t in sections["Cells"]}
    if "connectivity" not in cells or len(points) != n_points:
        raise InputError(f"{path}: not a VTU frame written by demcp (points or cells missing)")
    lines = cells["connectivity"][n_points:].reshape(-1, 2)
    if len(lines) != n_cells - n_points:
        raise InputError(f"{path}: {len(lines)} lines for {n_cells - n_points} line cells")
    return Frame(points, point_fields, lines, cell_fields)

