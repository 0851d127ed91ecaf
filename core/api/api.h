// The project's one entry layer, shared by the native CLI and the WASM binding
// so both give byte-identical JSON. Every function returns a JSON document:
// {"ok":true, ...} or {"ok":false,"code":"<code name>","message":"..."}.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace toricut {

struct Mesh;
struct ReadInfo;

// Progress: stage name ("read", "prepare", "curvature", "cycles", "classify",
// "seeds", "geodesics", "cuts", "verify") and a fraction in [0,1] of the
// whole job's components.
using ProgressFn = std::function<void(const std::string& stage, double fraction)>;

// Diagnosis report (README "info JSON schema"). options: {"weldTolerance": T}.
std::string infoJson(const uint8_t* data, size_t size, const std::string& fileName, const std::string& optionsJson,
                     bool allowExternalFiles = false);
// The same document for a file on disk, read with readMeshFile (glTF side-car
// files allowed): what `toricut info --json` prints.
std::string infoJsonFromFile(const std::string& path, const std::string& optionsJson);
// The same document for a mesh readMesh has already read (`info` its report), so a
// caller that needs both the mesh and the diagnosis reads the file once (the WASM
// binding's read with "diagnose").
std::string infoJsonOfMesh(const Mesh& welded, const ReadInfo& info);

// A reading of a file kept for a later call on the same file (the WASM binding
// keeps the page's last `read`): `bytes`, `fileName` and `weldTolerance` say what
// was read, `mesh` and `info` are readMesh's result. Owned by the caller, and
// used up by decomposeJson (its bytes freed, its mesh moved out).
struct ReadCache {
  std::vector<uint8_t>* bytes = nullptr;
  const std::string* fileName = nullptr;
  double weldTolerance = 0;
  Mesh* mesh = nullptr;
  const ReadInfo* info = nullptr;
};

// Decomposition result (README "decompose JSON schema"). options:
// {"alpha":1,"beta":0.5,"disjoint":false,"weldTolerance":0}. With `cache`, when
// it holds exactly these bytes, file name and weld tolerance, its mesh is used
// instead of reading the bytes again (the same result: readMesh is deterministic).
// `release`, when given, is called once the mesh is read, before the
// decomposition: a caller that owns `data` frees it there, so the file's bytes
// are not held through the run.
std::string decomposeJson(const uint8_t* data, size_t size, const std::string& fileName, const std::string& optionsJson,
                          const ProgressFn& progress = {}, bool allowExternalFiles = false, ReadCache* cache = nullptr,
                          const std::function<void()>& release = {});

}  // namespace toricut
