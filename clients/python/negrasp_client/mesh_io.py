"""read_mesh(path): a triangle mesh from an OBJ or PLY file, for build_request(mesh=...).

Plain Python, no numpy: `vertices` is a list of (x, y, z) floats in the file's units (the
gateway wants metres, centred on the object's bounding box; it rejects an object whose largest
side is outside 1 cm .. 1 m and names a millimetre mesh), `triangles` a list of (i, j, k)
0-based vertex indices. Polygons are split into fans. Formats:

* OBJ: `v x y z [w]` and `f a b c ...` with `a`, `a/t`, `a//n`, `a/t/n` and negative
  (relative) indices; other statements are ignored.
* PLY: ascii, binary_little_endian and binary_big_endian; the `vertex` element's x, y, z
  properties (any scalar type) and the `face` element's `vertex_indices`/`vertex_index` list;
  other elements and properties are skipped.

Malformed input raises ValueError naming the file and line or element.
"""
import os
import struct

__all__ = ["read_mesh"]

_PLY_TYPES = {  # name -> struct code
    "char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
    "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
    "float": "f", "float32": "f", "double": "d", "float64": "d",
}


def read_mesh(path):
    """Returns (vertices, triangles) of the OBJ or PLY mesh at `path` (by extension)."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        with open(path, errors="replace") as f:
            return _read_obj(f, path)
    if ext == ".ply":
        with open(path, "rb") as f:
            return _read_ply(f.read(), path)
    raise ValueError(f"{path}: unknown mesh format '{ext}' (expected .obj or .ply)")


def _fan(polygon, where, count):
    for i in polygon:
        if not 0 <= i < count:
            raise ValueError(f"{where}: vertex index {i} outside [0, {count})")
    return [(polygon[0], polygon[k], polygon[k + 1]) for k in range(1, len(polygon) - 1)]


def _read_obj(lines, path):
    vertices, faces = [], []
    for n, line in enumerate(lines, 1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        where = f"{path}:{n}"
        try:
            if words[0] == "v":
                if len(words) < 4:
                    raise ValueError("a vertex needs x y z")
                vertices.append(tuple(float(w) for w in words[1:4]))
            elif words[0] == "f":
                if len(words) < 4:
                    raise ValueError("a face needs at least 3 vertices")
                polygon = []
                for w in words[1:]:
                    i = int(w.split("/", 1)[0])
                    polygon.append(i - 1 if i > 0 else len(vertices) + i)
                faces.append((polygon, where))
        except ValueError as e:
            raise ValueError(f"{where}: {e}") from None
    triangles = []
    for polygon, where in faces:
        triangles += _fan(polygon, where, len(vertices))
    return vertices, triangles


def _read_ply(data, path):
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise ValueError(f"{path}: not a PLY file (no 'ply' ... 'end_header')")
    header = data[:end].decode("ascii", errors="replace").splitlines()
    body = data[data.index(b"\n", end) + 1:]
    fmt, elements = None, []  # elements: [name, count, [(name, type, count_type or None)]]
    for line in header[1:]:
        w = line.split()
        if not w or w[0] in ("comment", "obj_info"):
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append([w[1], int(w[2]), []])
        elif w[0] == "property" and elements:
            if w[1] == "list":
                elements[-1][2].append((w[4], w[3], w[2]))
            else:
                elements[-1][2].append((w[2], w[1], None))
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise ValueError(f"{path}: unsupported PLY format {fmt!r}")
    for _, _, props in elements:
        for name, t, ct in props:
            if t not in _PLY_TYPES or (ct is not None and ct not in _PLY_TYPES):
                raise ValueError(f"{path}: property {name}: unknown type {ct or t}")
    rows = _ply_rows_ascii(body, elements, path) if fmt == "ascii" else \
        _ply_rows_binary(body, elements, "<" if fmt == "binary_little_endian" else ">", path)
    vertices, triangles = [], []
    for name, _, props in elements:
        names = [p[0] for p in props]
        if name == "vertex":
            if not {"x", "y", "z"} <= set(names):
                raise ValueError(f"{path}: the vertex element has no x, y, z")
            ix, iy, iz = names.index("x"), names.index("y"), names.index("z")
            vertices = [(float(r[ix]), float(r[iy]), float(r[iz])) for r in rows[name]]
    for name, _, props in elements:
        names = [p[0] for p in props]
        if name == "face":
            key = "vertex_indices" if "vertex_indices" in names else "vertex_index"
            if key not in names:
                raise ValueError(f"{path}: the face element has no vertex_indices list")
            k = names.index(key)
            for f, r in enumerate(rows[name]):
                if len(r[k]) < 3:
                    raise ValueError(f"{path}: face {f} has {len(r[k])} vertices")
                triangles += _fan([int(i) for i in r[k]], f"{path}: face {f}", len(vertices))
    return vertices, triangles


def _ply_rows(elements, scalar, values):
    """{element name: rows}; scalar(type) reads one value, values(count_type, type) a list."""
    rows = {}
    for name, count, props in elements:
        rows[name] = [[scalar(t) if ct is None else values(ct, t) for _, t, ct in props]
                      for _ in range(count)]
    return rows


def _ply_rows_ascii(body, elements, path):
    tokens = iter(body.decode("ascii", errors="replace").split())

    def scalar(_):
        return float(next(tokens))

    def values(_, t):
        return [scalar(t) for _ in range(int(next(tokens)))]

    try:
        return _ply_rows(elements, scalar, values)
    except (StopIteration, ValueError):
        raise ValueError(f"{path}: PLY body ends early or holds a non-number") from None


def _ply_rows_binary(body, elements, order, path):
    pos = 0

    def unpack(code):
        nonlocal pos
        out = struct.unpack_from(order + code, body, pos)
        pos += struct.calcsize(order + code)
        return out

    def scalar(t):
        return unpack(_PLY_TYPES[t])[0]

    def values(ct, t):
        return list(unpack(f"{scalar(ct)}{_PLY_TYPES[t]}"))

    try:
        return _ply_rows(elements, scalar, values)
    except struct.error:
        raise ValueError(f"{path}: PLY body ends early") from None
