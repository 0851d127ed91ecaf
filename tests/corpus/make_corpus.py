#!/usr/bin/env python3
"""Writes the malformed-input corpus (tests/corpus/*) and its manifest
expected.txt. Each manifest line: <file> <stage> <expectation>
  read     <code>         toricut::readMesh fails with <code> (core/mesh/status.h names)
  prepare  <code>         reading succeeds, toricut::prepare fails with <code>
  prepare  ok k=v ...     reading and prepare succeed; k=v: components=N genus=a,b
                          boundaries=a,b split=N duplicate=N degenerate=N twosided=N
  decompose <code|ok>     reading succeeds, toricut::decompose gives <code>
                          (checked by decompose_degenerate_test)
Regression inputs found by fuzzing (fuzz-*) are added to expected.txt by hand.
Run from anywhere: python3 tests/corpus/make_corpus.py"""
import base64, json, math, os, struct

here = os.path.dirname(os.path.abspath(__file__))
manifest = []

def put(name, data, stage, expect):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)
    manifest.append(f"{name} {stage} {expect}")

tetra_v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
tetra_f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]

def obj(verts, faces, base=1):
    return "".join(f"v {x} {y} {z}\n" for x, y, z in verts) + "".join(
        "f " + " ".join(str(i + base) for i in f) + "\n" for f in faces)

def stl_binary(tris, count=None):
    out = b"\0" * 80 + struct.pack("<I", len(tris) if count is None else count)
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0)
        for p in t:
            out += struct.pack("<3f", *p)
        out += b"\0\0"
    return out

tetra_tris = [[tetra_v[i] for i in f] for f in tetra_f]

# --- binary STL
put("stl_truncated.stl", stl_binary(tetra_tris)[:84 + 50 * 2 + 17], "read", "truncated")
put("stl_shorter_than_header.stl", b"\0" * 50, "read", "truncated")
put("stl_count_2pow31.stl", stl_binary(tetra_tris[:1], count=2**31), "read", "too_large")
put("stl_count_more_than_file.stl", stl_binary(tetra_tris[:1], count=1000), "read", "truncated")
put("stl_nan.stl", stl_binary([[(0, 0, 0), (float("nan"), 0, 0), (0, 1, 0)]]), "read", "non_finite")
put("stl_zero_triangles.stl", stl_binary([]), "read", "empty_input")
# --- ascii STL
ascii_stl = "solid t\n" + "".join(
    "facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {x} {y} {z}\n" for x, y, z in t) + "endloop\nendfacet\n"
    for t in tetra_tris) + "endsolid t\n"
put("stl_ascii_truncated.stl", ascii_stl[:ascii_stl.index("endloop", 100)], "read", "truncated")
put("stl_ascii_inf.stl", ascii_stl.replace("vertex 1 0 0", "vertex inf 0 0", 1), "read", "non_finite")
put("stl_ascii_two_vertex_facet.stl",
    "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid t\n",
    "read", "bad_face")

# --- glTF / GLB
def gltf_doc(positions, indices, mode=4, uri=None, extra=None):
    pos = struct.pack(f"<{len(positions) * 3}f", *[c for p in positions for c in p])
    idx = struct.pack(f"<{len(indices)}I", *indices)
    blob = pos + idx
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": mode}]}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 1]},
            {"bufferView": 1, "componentType": 5125, "count": len(indices), "type": "SCALAR"}],
    }
    doc["buffers"][0]["uri"] = uri if uri is not None else \
        "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    if extra:
        extra(doc)
    return doc, blob

def glb(doc, blob):
    doc = dict(doc)
    doc["buffers"] = [{"byteLength": len(blob)}]
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    bin_ = blob + b"\0" * (-len(blob) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bin_), 0x004E4942) + bin_
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body

tetra_idx = [i for f in tetra_f for i in f]
good_doc, good_blob = gltf_doc(tetra_v, tetra_idx)
good_glb = glb(good_doc, good_blob)
put("glb_truncated_in_bin_chunk.glb", good_glb[:len(good_glb) - 20], "read", "truncated")
put("glb_header_only.glb", good_glb[:8], "read", "truncated")
put("glb_version_1.glb", good_glb[:4] + struct.pack("<I", 1) + good_glb[8:], "read", "bad_header")
put("glb_length_over_file.glb", good_glb[:8] + struct.pack("<I", len(good_glb) + 1000) + good_glb[12:], "read",
    "truncated")
put("glb_first_chunk_not_json.glb", good_glb[:16] + b"XXXX" + good_glb[20:], "read", "bad_header")
put("glb_json_chunk_length_2pow31.glb", good_glb[:12] + struct.pack("<I", 2**31) + good_glb[16:], "read", "truncated")
put("gltf_wrong_magic.glb", b"glTf" + good_glb[4:], "read", "unknown_format")
put("gltf_external_uri.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, uri="tetra.bin")[0]), "read",
    "external_resource")
put("gltf_malformed_json.gltf", json.dumps(good_doc)[:200], "read", "parse_error")
put("gltf_points_only.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, mode=0)[0]), "read", "no_triangles")
put("gltf_index_out_of_range.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx[:-1] + [7])[0]), "read",
    "index_out_of_range")
put("gltf_nan_position.gltf", json.dumps(gltf_doc([(0, 0, 0), (float("nan"), 0, 0)] + tetra_v[2:], tetra_idx)[0]),
    "read", "non_finite")
def huge_count(doc): doc["accessors"][0]["count"] = 2**40
put("gltf_accessor_count_2pow40.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, extra=huge_count)[0]), "read",
    "truncated")  # its 48-byte bufferView cannot hold 2^40 elements: refused before allocating
def past_view(doc): doc["accessors"][0]["count"] = 40
put("gltf_accessor_past_buffer_view.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, extra=past_view)[0]), "read",
    "truncated")
def missing_accessor(doc): doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9
put("gltf_missing_accessor.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, extra=missing_accessor)[0]), "read",
    "bad_header")
def node_cycle(doc):
    doc["nodes"] = [{"children": [1]}, {"children": [0], "mesh": 0}]
put("gltf_node_cycle.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, extra=node_cycle)[0]), "read", "bad_header")
# An accessor without a bufferView is zeros (then sparse): no byte backs its count, which
# is checked against maxTriangles before allocating (2^31 positions asked for 48 GiB).
def zero_filled(accessor):
    def edit(doc):
        del doc["accessors"][accessor]["bufferView"]
        doc["accessors"][accessor]["count"] = 2**31
    return edit
put("gltf_zero_filled_positions_2pow31.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, extra=zero_filled(0))[0]),
    "read", "too_large")
put("gltf_zero_filled_indices_2pow31.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, extra=zero_filled(1))[0]),
    "read", "parse_error")  # tinygltf itself refuses indices without a bufferView
# ... and a small one whose sparse values give every vertex: still read.
def sparse_positions(doc):
    blob = struct.pack("<12f", *[c for p in tetra_v for c in p]) + struct.pack("<12I", *tetra_idx) + \
        struct.pack("<4I", 0, 1, 2, 3)
    doc["buffers"][0] = {"byteLength": len(blob),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}
    doc["bufferViews"].append({"buffer": 0, "byteOffset": 96, "byteLength": 16})
    del doc["accessors"][0]["bufferView"]
    doc["accessors"][0]["sparse"] = {"count": 4, "indices": {"bufferView": 2, "componentType": 5125},
                                     "values": {"bufferView": 0}}
put("gltf_sparse_positions_without_buffer_view.gltf", json.dumps(gltf_doc(tetra_v, tetra_idx, extra=sparse_positions)[0]),
    "prepare", "ok components=1 genus=0 boundaries=0")
# 100000 nested arrays in "extras": crashed tinygltf (recursive) before the depth limit; now refused.
nested = json.dumps(good_doc)
nested = nested[:-1] + ', "extras": ' + "[" * 100000 + "]" * 100000 + "}"
put("gltf_deeply_nested_extras.gltf", nested, "read", "parse_error")
put("gltf_nesting_at_limit.gltf", json.dumps(good_doc)[:-1] + ', "extras": ' + "[" * 120 + "]" * 120 + "}", "prepare",
    "ok components=1 genus=0 boundaries=0")
put("gltf_truncated_nesting.gltf", '{"asset":' + "[" * 50000, "read", "parse_error")

# --- PLY
ply_head = "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n" \
           "element face {nf}\nproperty list uchar int vertex_indices\nend_header\n"
def ply_ascii(verts, faces, nv=None, nf=None):
    return ply_head.format(fmt="ascii", nv=len(verts) if nv is None else nv, nf=len(faces) if nf is None else nf) + \
        "".join(f"{x} {y} {z}\n" for x, y, z in verts) + \
        "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)
def ply_binary(verts, faces):
    out = ply_head.format(fmt="binary_little_endian", nv=len(verts), nf=len(faces)).encode()
    for p in verts:
        out += struct.pack("<3f", *p)
    for f in faces:
        out += struct.pack(f"<B{len(f)}i", len(f), *f)
    return out
good_ply_bin = ply_binary(tetra_v, tetra_f)
put("ply_binary_truncated.ply", good_ply_bin[:-7], "read", "truncated")
put("ply_binary_truncated_in_vertices.ply", good_ply_bin[:good_ply_bin.index(b"end_header\n") + 11 + 20], "read",
    "truncated")
put("ply_no_end_header.ply", ply_ascii(tetra_v, tetra_f).replace("end_header\n", ""), "read", "bad_header")
put("ply_vertex_count_2pow31.ply", ply_ascii(tetra_v, tetra_f, nv=2**31), "read", "too_large")
put("ply_face_count_2pow31.ply", ply_ascii(tetra_v, tetra_f, nf=2**31), "read", "too_large")
put("ply_faces_more_than_file.ply", ply_ascii(tetra_v, tetra_f, nf=9), "read", "truncated")
put("ply_negative_count.ply", ply_ascii(tetra_v, tetra_f, nv=-4), "read", "bad_header")
put("ply_index_out_of_range.ply", ply_ascii(tetra_v, tetra_f[:3] + [(1, 2, 4)]), "read", "index_out_of_range")
put("ply_negative_index.ply", ply_ascii(tetra_v, tetra_f[:3] + [(1, 2, -1)]), "read", "index_out_of_range")
put("ply_nan.ply", ply_ascii([(0, 0, 0), (float("nan"), 0, 0)] + tetra_v[2:], tetra_f), "read", "non_finite")
put("ply_two_vertex_face.ply", ply_ascii(tetra_v, tetra_f[:3] + [(1, 2)]), "read", "bad_face")
put("ply_wrong_magic.ply", "plx\n" + ply_ascii(tetra_v, tetra_f)[4:], "read", "unknown_format")
put("ply_unknown_format.ply", ply_ascii(tetra_v, tetra_f).replace("ascii", "binary_middle_endian"), "read",
    "bad_header")

# --- OBJ
put("obj_index_zero.obj", obj(tetra_v, tetra_f, base=0), "read", "index_out_of_range")
put("obj_index_out_of_range.obj", obj(tetra_v, tetra_f[:3] + [(1, 2, 9)]), "read", "index_out_of_range")
put("obj_relative_index_out_of_range.obj", obj(tetra_v, []) + "f -1 -2 -5\n", "read", "index_out_of_range")
put("obj_nan.obj", obj([(0, 0, 0), ("nan", 0, 0)] + tetra_v[2:], tetra_f), "read", "non_finite")
put("obj_two_vertex_face.obj", obj(tetra_v, tetra_f[:3]) + "f 1 2\n", "read", "bad_face")
put("obj_bad_number.obj", "v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "read", "parse_error")
put("obj_vertices_only.obj", obj(tetra_v, []), "read", "no_triangles")
put("obj_comments_only.obj", "# nothing here\n# at all\n", "read", "empty_input")
put("obj_binary_junk.obj", bytes(range(256)) * 4, "read", "unknown_format")
put("empty.obj", b"", "read", "empty_input")

# --- OFF
def off(verts, faces, nv=None, nf=None):
    return f"OFF\n{len(verts) if nv is None else nv} {len(faces) if nf is None else nf} 0\n" + \
        "".join(f"{x} {y} {z}\n" for x, y, z in verts) + \
        "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)
# header counts the remaining bytes cannot hold: a bad header, refused before allocating
put("off_faces_more_than_file.off", off(tetra_v, tetra_f, nf=10), "read", "bad_header")
put("off_vertices_more_than_file.off", off(tetra_v, [], nv=10, nf=0), "read", "bad_header")
# a count the bytes could hold, but the lines run out: truncated
put("off_faces_end_early.off", off(tetra_v, tetra_f, nf=5) + " " * 20, "read", "truncated")
put("off_negative_count.off", off(tetra_v, tetra_f, nv=-4), "read", "bad_header")
put("off_count_2pow31.off", off(tetra_v, tetra_f, nf=2**31), "read", "too_large")
put("off_index_out_of_range.off", off(tetra_v, tetra_f[:3] + [(1, 2, 4)]), "read", "index_out_of_range")
put("off_inf.off", off([(0, 0, 0), ("inf", 0, 0)] + tetra_v[2:], tetra_f), "read", "non_finite")
put("off_face_shorter_than_count.off", off(tetra_v, []).replace("4 0 0", "4 2 0") + "4 0 2 1\n3 0 1 3\n", "read",
    "parse_error")
put("off_binary.off", "OFF BINARY\n" + "\0" * 40, "read", "bad_header")
put("off_wrong_magic.off", "OFX\n" + off(tetra_v, tetra_f)[4:], "read", "unknown_format")

# --- topology (read succeeds; toricut::prepare decides)
# three triangles on edge (0,1)
put("topo_nonmanifold_edge.obj", obj([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)],
                                     [(0, 1, 2), (1, 0, 3), (0, 1, 4)]), "prepare", "non_manifold_edge")
# the same triangle twice with opposite orientation (a two-sided sheet): the pair is
# dropped, what remains (the tetrahedron without face 0) is a manifold disk
put("topo_opposite_duplicate_face.obj", obj(tetra_v, tetra_f + [(0, 1, 2)]), "prepare",
    "ok components=1 genus=0 boundaries=1 twosided=2")
# a two-face pillow: dropping the pair leaves nothing
put("topo_two_sided_pillow.obj", obj(tetra_v[:3], [(0, 1, 2), (0, 2, 1)]), "prepare", "empty_input")
# three faces on edge 0-1 plus a two-sided pair elsewhere: dropping the pair does not make it a manifold
nm_v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (5, 5, 5), (6, 5, 5), (5, 6, 5)]
put("topo_two_sided_and_nonmanifold_edge.obj", obj(nm_v, [(0, 1, 2), (1, 0, 3), (0, 1, 4), (5, 6, 7), (5, 7, 6)]),
    "prepare", "non_manifold_edge")
# Moebius strip: a band of 3 quads with a half twist
mob_v = []
for k in range(6):
    a = 2 * math.pi * k / 6
    w = 0.3 * math.cos(a / 2)
    h = 0.3 * math.sin(a / 2)
    mob_v.append((round((1 + w) * math.cos(a), 6), round((1 + w) * math.sin(a), 6), round(h, 6)))
    mob_v.append((round((1 - w) * math.cos(a), 6), round((1 - w) * math.sin(a), 6), round(-h, 6)))
mob_f = []
for k in range(6):
    a, b = 2 * k, 2 * k + 1
    if k < 5:
        c, d = 2 * k + 2, 2 * k + 3
    else:
        c, d = 1, 0  # the half twist: the strip's last rung meets the first rung reversed
    mob_f += [(a, b, d), (a, d, c)]
put("topo_moebius.obj", obj(mob_v, mob_f), "prepare", "non_orientable")
# two tetrahedra sharing vertex 0 (bow-tie): prepare splits it
tv2 = tetra_v + [(-1, 0, 0), (0, -1, 0), (0, 0, -1)]
tf2 = tetra_f + [(0, 4, 5), (0, 6, 4), (0, 5, 6), (4, 6, 5)]
put("topo_nonmanifold_vertex.obj", obj(tv2, tf2), "prepare", "ok components=2 genus=0,0 boundaries=0,0 split=1")
put("topo_duplicate_face.obj", obj(tetra_v, tetra_f + [tetra_f[0]]), "prepare",
    "ok components=1 genus=0 boundaries=0 duplicate=1")
put("topo_repeated_vertex_face.obj", obj(tetra_v, tetra_f + [(1, 1, 2)]), "prepare",
    "ok components=1 genus=0 boundaries=0 degenerate=1")
# a zero-area face (three distinct collinear vertices) in a closed surface: the tetrahedron with
# vertex m on edge ab, face acb split into acm, mcb and the sliver amb. Kept: it is valid topology.
flat_v = tetra_v + [(0.5, 0, 0)]
flat_f = [(0, 2, 4), (4, 2, 1), (0, 4, 1)] + tetra_f[1:]
put("topo_zero_area_face.obj", obj(flat_v, flat_f), "prepare", "ok components=1 genus=0 boundaries=0")
put("topo_two_components.obj", obj(tv2[:4] + [(p[0] + 5, p[1], p[2]) for p in tetra_v],
                                  tetra_f + [tuple(i + 4 for i in f) for f in tetra_f]),
    "prepare", "ok components=2 genus=0,0 boundaries=0,0")
put("topo_open_square.obj", obj([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [(0, 1, 2), (0, 2, 3)]), "prepare",
    "ok components=1 genus=0 boundaries=1")
# a triangulated torus (n x m grid) as OFF
def torus(n, m, R=2.0, r=0.7, shift=0.0):
    v = [(round((R + r * math.cos(2 * math.pi * j / m)) * math.cos(2 * math.pi * i / n) + shift, 6),
          round((R + r * math.cos(2 * math.pi * j / m)) * math.sin(2 * math.pi * i / n), 6),
          round(r * math.sin(2 * math.pi * j / m), 6)) for i in range(n) for j in range(m)]
    f = []
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, i * m + (j + 1) % m
            c, d = ((i + 1) % n) * m + j, ((i + 1) % n) * m + (j + 1) % m
            f += [(a, c, d), (a, d, b)]
    return v, f
tv, tf = torus(12, 8)
put("topo_torus_with_hole.obj", obj(tv, tf[2:]), "prepare", "ok components=1 genus=1 boundaries=1")

# --- decompose (read succeeds; toricut::decompose decides)
put("decompose_genus_zero.obj", obj(tetra_v, tetra_f), "decompose", "genus_zero")
put("decompose_two_spheres.obj", obj(tv2[:4] + [(p[0] + 5, p[1], p[2]) for p in tetra_v],
                                     tetra_f + [tuple(i + 4 for i in f) for f in tetra_f]), "decompose", "genus_zero")
put("decompose_moebius.obj", obj(mob_v, mob_f), "decompose", "non_orientable")
put("decompose_nonmanifold_edge.obj", obj([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)],
                                          [(0, 1, 2), (1, 0, 3), (0, 1, 4)]), "decompose", "non_manifold_edge")
t2v, t2f = torus(12, 8, shift=8.0)
put("decompose_torus_and_sphere.off", off(tv + [(p[0] - 5, p[1], p[2]) for p in tetra_v],
                                          tf + [tuple(i + len(tv) for i in f) for f in tetra_f]), "decompose", "ok")

with open(os.path.join(here, "expected.txt"), "w") as f:
    f.write("# generated by make_corpus.py; fuzzing regressions are listed in expected-fuzz.txt\n")
    f.write("\n".join(manifest) + "\n")
