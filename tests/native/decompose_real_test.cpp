// Real meshes shipped by Debian packages (libcgal-demo, assimp-testmodels): every one of genus g >= 1 is
// decomposed into g certified parts of genus 1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "decompose/decompose.h"
#include "io/read.h"
#include "support/fixtures.h"

using namespace toricut;

namespace {

struct RealCase {
  const char* file;
  int genus;
};

class RealMesh : public ::testing::TestWithParam<RealCase> {};

// The test name of a case: its file name without the extension.
std::string caseName(const ::testing::TestParamInfo<RealCase>& i) {
  std::string n = i.param.file;
  n = n.substr(0, n.find('.'));
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

// Reads a libcgal-demo mesh and decomposes it with the default options.
void decomposeCgal(const char* file, DecomposeResult& r) {
  const std::string path = toricut::testing::cgalMesh(file);
  TORICUT_REQUIRE_CGAL(path);
  Mesh mesh;
  ReadInfo info;
  ASSERT_TRUE(readMeshFile(path, {}, mesh, info).ok());
  const Status s = decompose(mesh, {}, r);
  ASSERT_TRUE(s.ok()) << codeName(s.code) << ": " << s.message;
}

TEST_P(RealMesh, EveryPartHasGenusOneAndTheCertificateHolds) {
  DecomposeResult r;
  decomposeCgal(GetParam().file, r);
  if (::testing::Test::HasFatalFailure() || ::testing::Test::IsSkipped()) return;
  EXPECT_EQ(r.genus, GetParam().genus);
  EXPECT_EQ(r.numParts, GetParam().genus);
  ASSERT_TRUE(r.certificate.ok) << (r.certificate.failures.empty() ? "" : r.certificate.failures[0]);
  for (const CertificatePart& p : r.certificate.partList) {
    EXPECT_EQ(p.genus, 1) << "part " << p.label;
    EXPECT_TRUE(p.connected) << "part " << p.label;
  }
}

// Seeds are made round the terminal tunnels where those fit, round shortest
// loops elsewhere: together exactly one per part (core/seeds/seeds.h).
TEST(RealMeshSeeds, EveryPartHasOneSeedMadeRoundATerminalOrALoop) {
  DecomposeResult r;
  decomposeCgal("boeing.off", r);
  if (::testing::Test::HasFatalFailure() || ::testing::Test::IsSkipped()) return;
  ASSERT_EQ(r.components.size(), 1u);
  EXPECT_EQ(r.components[0].seedsFromTerminals + r.components[0].seedsFromLoops, r.components[0].genus);
  EXPECT_EQ(r.terminals.size(), static_cast<size_t>(r.numParts));
  ASSERT_TRUE(r.certificate.ok) << (r.certificate.failures.empty() ? "" : r.certificate.failures[0]);
  EXPECT_TRUE(r.certificate.terminalsOk);
}

// Real meshes with many boundary loops. Seeds may pass a boundary's vertices
// and hold its faces (docs/algorithm.md §6.3), and cuts may pass them too (the
// partition runs on the real faces, §6.5), so the tori are made of the input's
// own triangles: no refinement.
//   polygon_mesh.off: 14 boundary loops, some ringing its handles so closely
//     that every loop round them passes a boundary vertex;
//   elephant-with-holes.off: 106 boundary loops, some a few edges apart.
class RealMeshBoundaries : public ::testing::TestWithParam<RealCase> {};

TEST_P(RealMeshBoundaries, ManyBoundariesCloseTogetherNeedNoRefinement) {
  DecomposeResult r;
  decomposeCgal(GetParam().file, r);
  if (::testing::Test::HasFatalFailure() || ::testing::Test::IsSkipped()) return;
  ASSERT_TRUE(r.certificate.ok) << (r.certificate.failures.empty() ? "" : r.certificate.failures[0]);
  EXPECT_EQ(r.refinementLevels, 0);
  EXPECT_EQ(r.numParts, GetParam().genus);
}

INSTANTIATE_TEST_SUITE_P(CgalBoundaries, RealMeshBoundaries,
                         ::testing::Values(RealCase{"polygon_mesh.off", 4}, RealCase{"elephant-with-holes.off", 3}),
                         caseName);

// CAD assemblies (Debian's assimp-testmodels): the Khronos 2CylinderEngine as
// a GLB (genus 157, 962 boundary loops, two-sided sheets, 678 non-manifold
// vertices) and its Draco-compressed twin (a different mesh: quantised
// positions, genus 161, 706 boundary loops), 96 components each. Every
// component of genus >= 1 is decomposed into certified tori (the certificate
// also checks that no two terminals share a vertex of the input), the genus-0
// ones stay whole (-1).
struct AssemblyCase {
  const char* file;  // under /usr/share/assimp/models/glTF2/
  const char* name;
  int genus;
};

class RealMeshAssembly : public ::testing::TestWithParam<AssemblyCase> {};

TEST_P(RealMeshAssembly, EveryComponentOfACadAssemblyIsDecomposed) {
  const std::string path = std::string("/usr/share/assimp/models/glTF2/") + GetParam().file;
  TORICUT_REQUIRE_ASSIMP(path);
  Mesh mesh;
  ReadInfo info;
  ASSERT_TRUE(readMeshFile(path, {}, mesh, info).ok());
  DecomposeResult r;
  const Status s = decompose(mesh, {}, r);
  ASSERT_TRUE(s.ok()) << codeName(s.code) << ": " << s.message;
  ASSERT_TRUE(r.certificate.ok) << (r.certificate.failures.empty() ? "" : r.certificate.failures[0]);
  EXPECT_TRUE(r.certificate.terminalsOk);
  EXPECT_EQ(r.genus, GetParam().genus);
  EXPECT_EQ(r.numParts, GetParam().genus);
  int32_t whole = 0;
  for (const DecomposedComponent& c : r.components) whole += c.genus == 0;
  EXPECT_GT(whole, 0) << "genus-0 components";
  for (const CertificatePart& p : r.certificate.partList) {
    EXPECT_EQ(p.genus, 1) << "part " << p.label;
    EXPECT_TRUE(p.connected) << "part " << p.label;
  }
}

INSTANTIATE_TEST_SUITE_P(Assimp, RealMeshAssembly,
                         ::testing::Values(AssemblyCase{"draco/2CylinderEngine.gltf", "engine_draco", 161},
                                           AssemblyCase{"2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "engine_glb",
                                                        157}),
                         [](const ::testing::TestParamInfo<AssemblyCase>& i) { return std::string(i.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Cgal, RealMesh,
    ::testing::Values(RealCase{"eight.off", 2}, RealCase{"3torus.off", 3}, RealCase{"double-torus-example.off", 2},
                      RealCase{"double-torus-3-holes.off", 2}, RealCase{"joint.off", 2}, RealCase{"helmet.off", 3},
                      RealCase{"anchor.off", 4}, RealCase{"femur.off", 2}, RealCase{"elephant.off", 3},
                      RealCase{"couplingdown.off", 9}, RealCase{"turbine.off", 11}, RealCase{"knot2.off", 2},
                      RealCase{"refined_elephant.off", 3}, RealCase{"boeing.off", 10},
                      RealCase{"elephant-with-holes.off", 3}, RealCase{"polygon_mesh.off", 4}),
    caseName);

}  // namespace
