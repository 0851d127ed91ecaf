// Mesh readers: OBJ, glTF 2.0 (.gltf / .glb, through tinygltf), PLY (ascii and
// binary), STL (ascii and binary), OFF. All work from a byte buffer (the
// browser has no files); readMeshFile adds side-car files for .gltf natively.
//
// Triangle order (every later result labels triangles in exactly this order):
// faces in file order, each polygon fan-triangulated (v0,v1,v2), (v0,v2,v3), ...;
// for glTF, the primitives of the default scene's nodes in depth-first node
// order, meshes' primitives in order, strips and fans converted in order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

struct ReadOptions {
  double weldTolerance = 0;                // 0 = exact weld by position; > 0: absolute distance (warns)
  bool allowExternalFiles = false;         // glTF side-car .bin / URIs (only readMeshFile sets this)
  size_t maxBytes = size_t(2) << 30;       // refuse larger inputs (TooLarge)
  size_t maxTriangles = size_t(50) << 20;  // checked before allocating
};

struct ReadInfo {
  std::string format;          // "obj", "gltf", "glb", "ply", "stl", "off"
  int64_t fileVertices = 0;    // vertices as stored in the file (before welding)
  int64_t fileFaces = 0;       // faces / polygons as stored
  int64_t triangles = 0;       // after fan triangulation
  int64_t mergedVertices = 0;  // vertices removed by welding
  std::vector<std::string> warnings;
};

// The file's own shading attributes, where it has them, per triangle corner:
// corner i of triangle t is entry 3t+i, in the order of `Mesh::triangles`
// (the welded topology does not depend on them). Per-vertex attributes of the
// file (PLY, glTF) are copied to the corners of each vertex; OBJ's vn / vt
// indices and STL's facet normals are per corner already. A list is empty
// unless every corner of every triangle has a value (an OBJ with `vt` on some
// faces only, a glTF with NORMAL on some primitives only, ... gives none).
struct MeshAttributes {
  std::vector<float> normals;  // 9 per triangle (x, y, z per corner) or empty; as in the file (not renormalised, but
                               // glTF normals are transformed by the node's normal matrix and renormalised)
  std::vector<float> uvs;      // 6 per triangle (u, v per corner) or empty; v up as in OBJ and PLY (origin at the
                               // image's bottom left): glTF's v (origin top left) is returned as 1 - v
  bool empty() const { return normals.empty() && uvs.empty(); }
};

// Reads and welds. `mesh` receives the welded mesh: triangles in the documented
// order, vertex ids compacted in order of first appearance in the file's vertex list.
// Unreferenced file vertices are kept (the diagnosis reports them).
// `attributes` (optional) receives the file's normals and UVs (MeshAttributes);
// `mesh` and `info` are the same with or without it.
Status readMesh(const uint8_t* data, size_t size, const std::string& fileName, const ReadOptions& options, Mesh& mesh,
                ReadInfo& info, MeshAttributes* attributes = nullptr);
Status readMeshFile(const std::string& path, const ReadOptions& options, Mesh& mesh, ReadInfo& info,
                    MeshAttributes* attributes = nullptr);

// Welding alone (used by readMesh). tolerance 0 = bit-identical positions (-0 == +0).
// `remap[v]` = welded id of input vertex v.
int64_t weldVertices(const Mesh& soup, double tolerance, Mesh& welded, std::vector<int32_t>* remap = nullptr);

}  // namespace toricut
