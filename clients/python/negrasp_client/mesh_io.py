"""read_mesh(path): a triangle mesh from an OBJ or PLY file, for build_request(mesh=...).

Plain Python, no numpy. read_mesh returns a Mesh: it unpacks as `vertices, triangles` and also
carries the file's part labels. `vertices` is a list of (x, y, z) floats in the file's units (the
gateway wants metres, centred on the object's bounding box; it rejects an object whose largest
side is outside 1 cm .. 1 m and names a millimetre mesh), `triangles` a list of (i, j, k)
0-based vertex indices. Polygons are split into fans. Formats:

* OBJ: `v x y z [w]` and `f a b c ...` with `a`, `a/t`, `a//n`, `a/t/n` and negative
  (relative) indices. Part labels are groups: a face's part is its `g <name>` group (its
  `usemtl`, then its `o`, in a file without `g`; `g default` is no part); labels follow first
  appearance unless `# part <label> <name>` comments fix them. Other statements are ignored.
* PLY: ascii, binary_little_endian and binary_big_endian; the `vertex` element's x, y, z
  properties (any scalar type) and the `face` element's `vertex_indices`/`vertex_index` list.
  Part labels are an integer `label` property of the vertex or the face element, each label
  named by a header line `comment part <label> <name>`. Other elements and properties are
  skipped.

The same formats negrasp-cli reads (clients/cli/object_file.h). Label -1 is "no part". Malformed
input, or a label with no name, raises ValueError naming the file and line or element.
"""
import math
import os
import random
import struct

__all__ = ["Mesh", "labelled_points", "read_mesh"]


class Mesh(tuple):
    """(vertices, triangles), with the part labels of the file.

    vertex_labels: one int per vertex, or None; face_labels: one int per triangle, or None
    (index into part_names, -1 = no part); part_names: label -> name (empty without labels).
    A point cloud file reads as vertices with no triangles.
    """

    def __new__(cls, vertices, triangles, vertex_labels=None, face_labels=None, part_names=()):
        mesh = super().__new__(cls, (vertices, triangles))
        mesh.vertex_labels = vertex_labels
        mesh.face_labels = face_labels
        mesh.part_names = list(part_names)
        return mesh

    @property
    def vertices(self):
        return self[0]

    @property
    def triangles(self):
        return self[1]

_PLY_TYPES = {  # name -> struct code
    "char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
    "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
    "float": "f", "float32": "f", "double": "d", "float64": "d",
}


def read_mesh(path):
    """Returns the Mesh (vertices, triangles and part labels) of the OBJ or PLY at `path`."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        with open(path, errors="replace") as f:
            return _read_obj(f, path)
    if ext == ".ply":
        with open(path, "rb") as f:
            return _read_ply(f.read(), path)
    raise ValueError(f"{path}: unknown mesh format '{ext}' (expected .obj or .ply)")


def labelled_points(mesh, count=2048, seed=1):
    """(points, labels): `count` points on the surface of a labelled Mesh, area-weighted and
    seeded, each with its triangle's label (vertex labels are carried onto triangles by majority
    vote of the three corners), for build_request(points=..., point_labels=...,
    part_names=mesh.part_names). A Mesh without triangles gives its vertices and vertex labels.
    ValueError when the mesh has no labels."""
    if mesh.face_labels is None and mesh.vertex_labels is None:
        raise ValueError("labelled_points: the mesh has no part labels")
    if not mesh.triangles:
        return list(mesh.vertices), list(mesh.vertex_labels)
    labels = mesh.face_labels
    if labels is None:
        v = mesh.vertex_labels
        labels = [v[b] if v[b] == v[c] != v[a] else v[a] for a, b, c in mesh.triangles]
    areas = []
    for a, b, c in mesh.triangles:
        pa, pb, pc = mesh.vertices[a], mesh.vertices[b], mesh.vertices[c]
        u = [pb[k] - pa[k] for k in range(3)]
        w = [pc[k] - pa[k] for k in range(3)]
        cross = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        areas.append(math.sqrt(sum(x * x for x in cross)) / 2)
    rng = random.Random(seed)
    chosen = rng.choices(range(len(areas)), weights=areas, k=count)
    points = []
    for t in chosen:
        a, b, c = (mesh.vertices[i] for i in mesh.triangles[t])
        r1, r2 = math.sqrt(rng.random()), rng.random()
        points.append(tuple((1 - r1) * a[k] + r1 * (1 - r2) * b[k] + r1 * r2 * c[k]
                            for k in range(3)))
    return points, [labels[t] for t in chosen]


def _fan(polygon, where, count):
    for i in polygon:
        if not 0 <= i < count:
            raise ValueError(f"{where}: vertex index {i} outside [0, {count})")
    return [(polygon[0], polygon[k], polygon[k + 1]) for k in range(1, len(polygon) - 1)]


def _check_labels(labels, part_names, path, what):
    for i, label in enumerate(labels or ()):
        if label >= 0 and (label >= len(part_names) or not part_names[label]):
            raise ValueError(f"{path}: {what} {i} has label {label}, which has no name; add the "
                             f"header line 'comment part {label} <name>'")


_OBJ_GROUP_KINDS = ("g", "usemtl", "o")  # the first kind the file uses names the parts


def _read_obj(lines, path):
    vertices, faces = [], []
    current = {k: None for k in _OBJ_GROUP_KINDS}
    comments = {}  # label -> name, from "# part <label> <name>"
    for n, line in enumerate(lines, 1):
        code, _, comment = line.partition("#")
        part = comment.split()
        if len(part) == 3 and part[0] == "part" and part[1].isdigit():
            comments[int(part[1])] = part[2]
        words = code.split()
        if not words:
            continue
        where = f"{path}:{n}"
        try:
            if words[0] in _OBJ_GROUP_KINDS:
                name = words[1] if len(words) > 1 else ""
                current[words[0]] = None if not name or (words[0] == "g" and name == "default") \
                    else name
            elif words[0] == "v":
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
                faces.append((polygon, where, dict(current)))
        except ValueError as e:
            raise ValueError(f"{where}: {e}") from None
    triangles, groups = [], []
    for polygon, where, group in faces:
        fan = _fan(polygon, where, len(vertices))
        triangles += fan
        groups += [group] * len(fan)
    kind = next((k for k in _OBJ_GROUP_KINDS if any(g[k] for g in groups)), None)
    if kind is None:
        return Mesh(vertices, triangles)
    part_names = [""] * (max(comments) + 1 if comments else 0)
    for label, name in comments.items():
        part_names[label] = name
    label_of = {name: label for label, name in comments.items()}
    face_labels = []
    for g in groups:
        name = g[kind]
        if name is not None and name not in label_of:
            label_of[name] = len(part_names)
            part_names.append(name)
        face_labels.append(-1 if name is None else label_of[name])
    return Mesh(vertices, triangles, face_labels=face_labels, part_names=part_names)


def _read_ply(data, path):
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise ValueError(f"{path}: not a PLY file (no 'ply' ... 'end_header')")
    header = data[:end].decode("ascii", errors="replace").splitlines()
    body = data[data.index(b"\n", end) + 1:]
    fmt, elements = None, []  # elements: [name, count, [(name, type, count_type or None)]]
    comments = {}  # label -> name, from "comment part <label> <name>"
    for line in header[1:]:
        w = line.split()
        if len(w) == 4 and w[:2] == ["comment", "part"] and w[2].isdigit():
            comments[int(w[2])] = w[3]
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
    vertices, triangles, vertex_labels, face_labels, face_element_labels = [], [], None, None, None
    for name, _, props in elements:
        names = [p[0] for p in props]
        if name == "vertex":
            if not {"x", "y", "z"} <= set(names):
                raise ValueError(f"{path}: the vertex element has no x, y, z")
            ix, iy, iz = names.index("x"), names.index("y"), names.index("z")
            vertices = [(float(r[ix]), float(r[iy]), float(r[iz])) for r in rows[name]]
            if "label" in names:
                vertex_labels = _ply_labels(rows[name], names.index("label"), path, "vertex")
    for name, _, props in elements:
        names = [p[0] for p in props]
        if name == "face":
            key = "vertex_indices" if "vertex_indices" in names else "vertex_index"
            if key not in names:
                raise ValueError(f"{path}: the face element has no vertex_indices list")
            k = names.index(key)
            labels = _ply_labels(rows[name], names.index("label"), path, "face") \
                if "label" in names else None
            face_labels = [] if labels is not None else None
            face_element_labels = labels
            for f, r in enumerate(rows[name]):
                if len(r[k]) < 3:
                    raise ValueError(f"{path}: face {f} has {len(r[k])} vertices")
                fan = _fan([int(i) for i in r[k]], f"{path}: face {f}", len(vertices))
                triangles += fan
                if labels is not None:
                    face_labels += [labels[f]] * len(fan)
    part_names = [""] * (max(comments) + 1 if comments else 0)
    for label, name in comments.items():
        part_names[label] = name
    _check_labels(vertex_labels, part_names, path, "vertex")
    _check_labels(face_element_labels, part_names, path, "face")
    return Mesh(vertices, triangles, vertex_labels, face_labels, part_names)


def _ply_labels(rows, k, path, what):
    labels = []
    for i, r in enumerate(rows):
        value = r[k]
        if not math.isfinite(value) or value != int(value) or value < -1:
            raise ValueError(f"{path}: {what} {i} has invalid label {value}")
        labels.append(int(value))
    return labels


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
