#!/usr/bin/env python3
"""Writes the reader fixtures in tests/data (valid files of every layout, and the malformed
corpus). Run from the repository root; the output is committed, so this only documents and
reproduces how the files were made."""
import os
import struct

VALID = "tests/data/valid"
BAD = "tests/data/malformed"
NPY = "tests/data/npy"

# A unit cube: 8 vertices, 6 quads (12 triangles), outward winding.
V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
Q = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
T = [t for q in Q for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def write(path, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(path, mode) as f:
        f.write(data)


def off():
    lines = ["# a cube", "OFF", "", "8 6 0"]
    lines += ["%g %g %g" % v for v in V]
    lines += ["4 %d %d %d %d" % q for q in Q]
    write(f"{VALID}/cube.off", "\n".join(lines) + "\n")
    # Counts on the header line, CRLF line endings, a colour after each face.
    lines = ["OFF 8 12 0"] + ["%g %g %g" % v for v in V] + ["3 %d %d %d 255 0 0" % t for t in T]
    write(f"{VALID}/cube_crlf.off", "\r\n".join(lines) + "\r\n")


def obj():
    lines = ["# every face form", "mtllib cube.mtl", "o cube"]
    lines += ["v %g %g %g" % v for v in V]
    lines += ["vt 0 0", "vt 1 0", "vt 1 1", "vn 0 0 1", "g sides", "s off"]
    forms = ["{}", "{}/1", "{}//1", "{}/2/1"]
    for i, q in enumerate(Q[:4]):
        lines.append("f " + " ".join(forms[i].format(v + 1) for v in q))
    # The last two faces with relative (negative) indices, as triangles.
    for q in Q[4:]:
        for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
            lines.append("f " + " ".join(str(v - 8) for v in t))
    lines.append("l 1 2")
    write(f"{VALID}/cube.obj", "\n".join(lines) + "\n")


def ply_header(fmt, vertex_props, face_list, extra_element=False):
    h = ["ply", f"format {fmt} 1.0", "comment reliefseg fixture", "element vertex 8"]
    h += [f"property {t} {n}" for t, n in vertex_props]
    h += ["element face 6", f"property {face_list} vertex_indices", "property uchar flags"]
    if extra_element:
        h += ["element edge 2", "property int vertex1", "property int vertex2"]
    h.append("end_header")
    return "\n".join(h) + "\n"


def ply():
    # z first, normals and a colour in between, quads, an unknown element at the end.
    props = [("float", "z"), ("float", "nx"), ("double", "x"), ("uchar", "red"),
             ("int", "y"), ("list uchar float", "extra")]
    text = ply_header("ascii", props, "list uchar int", extra_element=True)
    for x, y, z in V:
        text += f"{z} 0 {x} 255 {y} 2 0.5 0.25\n"
    for q in Q:
        text += "4 %d %d %d %d 7\n" % q
    text += "0 1\n1 2\n"
    write(f"{VALID}/cube_ascii.ply", text)
    for fmt, end in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        props = [("double", "x"), ("float", "y"), ("short", "z"), ("uchar", "red"),
                 ("list ushort int", "extra")]
        data = ply_header(fmt, props, "list int uint", extra_element=True).encode()
        for x, y, z in V:
            data += struct.pack(end + "dfhBH", x, y, z, 9, 1) + struct.pack(end + "i", 5)
        for q in Q:
            data += struct.pack(end + "i4IB", 4, *q, 3)
        data += struct.pack(end + "4i", 0, 1, 1, 2)
        write(f"{VALID}/cube_{fmt}.ply", data)


def stl():
    def normal(t):
        return (0.0, 0.0, 0.0)

    text = "solid cube\n"
    for t in T:
        text += "  facet normal 0 0 0\n    outer loop\n"
        for v in t:
            text += "      vertex %g %g %g\n" % V[v]
        text += "    endloop\n  endfacet\n"
    text += "endsolid cube\n"
    write(f"{VALID}/cube_ascii.stl", text)
    body = struct.pack("<I", len(T))
    for t in T:
        body += struct.pack("<3f", *normal(t))
        for v in t:
            body += struct.pack("<3f", *V[v])
        body += struct.pack("<H", 0)
    write(f"{VALID}/cube_binary.stl", b"binary cube".ljust(80, b" ") + body)
    # Binary files whose header starts with "solid" exist in the wild.
    write(f"{VALID}/cube_binary_solid.stl", b"solid but binary".ljust(80, b" ") + body)
    return body


def malformed(stl_body):
    cube_off = open(f"{VALID}/cube.off").read()
    bad = {
        "empty.off": "",
        "bad_header.off": "FFO\n8 6 0\n",
        "huge_counts.off": "OFF\n1000000000000 1000000000000 0\n0 0 0\n",
        "negative_count.off": "OFF\n-3 1 0\n",
        "truncated_vertices.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n",
        "truncated_faces.off": "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        "bad_coordinate.off": "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
        "index_out_of_range.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
        "nan.off": "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
        "face_too_few.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
        "repeated_index.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n",
        "huge_face_size.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n",
        "missing_counts.off": "OFF\n",
        "short_face.off": cube_off.replace("4 0 3 2 1", "4 0 3"),
        "bad_vertex.obj": "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
        "zero_index.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
        "out_of_range.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n",
        "relative_before_first.obj": "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n",
        "bad_corner.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3x\n",
        "inf.obj": "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n",
        "huge_index.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999\n",
        "no_magic.ply": "plx\nformat ascii 1.0\nend_header\n",
        "no_end_header.ply": "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",
        "no_format.ply": "ply\nelement vertex 0\nend_header\n",
        "unknown_format.ply": "ply\nformat binary_middle_endian 1.0\nend_header\n",
        "unknown_type.ply": "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
        "no_xyz.ply": "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
        "property_before_element.ply": "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
        "element_without_properties.ply": "ply\nformat binary_little_endian 1.0\nelement junk 1000000000000\nend_header\n",
        "float_index_list.ply": "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        "huge_count_ascii.ply": "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n",
        "truncated_ascii.ply": "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
        "ascii_index_out_of_range.ply": "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
    }
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\n"
              "property float y\nproperty float z\nelement face {}\n"
              "property list uchar int vertex_indices\nend_header\n")
    verts = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    bad["huge_count_binary.ply"] = header.format(10**12, 1).encode() + verts
    bad["truncated_binary.ply"] = header.format(3, 1).encode() + verts[:20]
    bad["bad_list_length.ply"] = header.format(3, 1).encode() + verts + struct.pack("<B", 255)
    bad["binary_index_out_of_range.ply"] = (header.format(3, 1).encode() + verts +
                                            struct.pack("<B3i", 3, 0, 1, -7))
    bad["binary_nan.ply"] = (header.format(3, 1).encode() + struct.pack("<9f", 0, 0, 0, float("nan"), 0, 0, 0, 1, 0)
                             + struct.pack("<B3i", 3, 0, 1, 2))
    bad["short_binary.stl"] = b"\x00" * 40
    bad["count_mismatch.stl"] = b"x" * 80 + struct.pack("<I", 1000) + stl_body[4:]
    bad["vertex_outside_loop.stl"] = "solid a\nvertex 0 0 0\nendsolid a\n"
    bad["unterminated.stl"] = "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
    bad["bad_number.stl"] = "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\nendloop\nendfacet\nendsolid a\n"
    bad["two_vertex_facet.stl"] = "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid a\n"
    for name, data in bad.items():
        write(f"{BAD}/{name}", data)


def npy():
    """Seeds of the .npy reader's fuzzer (transfer reads heightmap.npy): valid arrays as
    write_npy and numpy.save write them, then ones it refuses (a size that does not match the
    data, Fortran order, a malformed shape)."""
    os.makedirs(NPY, exist_ok=True)

    def file(header, data, version=1):
        header += " " * (63 - (len(header) + 10 + 2 * (version > 1)) % 64) + "\n"
        size = struct.pack("<H", len(header)) if version == 1 else struct.pack("<I", len(header))
        return b"\x93NUMPY" + bytes([version, 0]) + size + header.encode() + data

    f4 = struct.pack("<6f", 1, -2.5, float("nan"), 4, 5, 6)
    write(f"{NPY}/f4_2x3.npy", file("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", f4))
    write(f"{NPY}/f8_vector.npy",
          file("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", struct.pack("<2d", 0.25, -8)))
    write(f"{NPY}/v2_any_order.npy",
          file('{"shape": (1, 2), "fortran_order": False, "descr": "<f4"}', struct.pack("<2f", 1, 2), 2))
    write(f"{NPY}/bad_size.npy", file("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }", f4))
    write(f"{NPY}/bad_fortran.npy", file("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 3), }", f4))
    write(f"{NPY}/bad_shape.npy", file("{'descr': '<f4', 'fortran_order': False, 'shape': (2, x), }", f4))


if __name__ == "__main__":
    os.makedirs(VALID, exist_ok=True)
    os.makedirs(BAD, exist_ok=True)
    off()
    obj()
    ply()
    malformed(stl())
    npy()
