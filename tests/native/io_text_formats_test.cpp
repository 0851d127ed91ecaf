// Readers of the text formats (OBJ, OFF, ascii PLY, ascii STL) on tiny literal meshes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/read.h"

namespace toricut {
namespace {

Status readText(const std::string& text, const std::string& name, Mesh& mesh, ReadInfo& info,
                const ReadOptions& options = {}) {
  return readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), name, options, mesh, info);
}

std::vector<int32_t> tri(const Mesh& m, size_t t) { return {m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}; }

const char* kTetraObj =
    "# tetrahedron\n"
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(IoObj, TetrahedronReadsFourVerticesAndFourTriangles) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(kTetraObj, "tetra.obj", m, info).ok());
  EXPECT_EQ(info.format, "obj");
  EXPECT_EQ(m.numVertices(), 4u);
  EXPECT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 2, 1}));
  EXPECT_EQ(tri(m, 3), (std::vector<int32_t>{1, 2, 3}));
  EXPECT_EQ(m.position(3), (Vec3{0, 0, 1}));
  EXPECT_EQ(info.fileVertices, 4);
  EXPECT_EQ(info.fileFaces, 4);
  EXPECT_EQ(info.triangles, 4);
  EXPECT_EQ(info.mergedVertices, 0);
}

TEST(IoObj, QuadFacesAreFanTriangulatedInOrder) {
  const std::string cube =
      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(cube, "cube.obj", m, info).ok());
  EXPECT_EQ(m.numVertices(), 8u);
  ASSERT_EQ(m.numTriangles(), 12u);
  EXPECT_EQ(info.fileFaces, 6);
  EXPECT_EQ(info.triangles, 12);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 3, 2}));
  EXPECT_EQ(tri(m, 1), (std::vector<int32_t>{0, 2, 1}));
  EXPECT_EQ(tri(m, 11), (std::vector<int32_t>{3, 4, 7}));
}

TEST(IoObj, PentagonBecomesThreeTriangles) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n", "p.obj", m, info).ok());
  ASSERT_EQ(m.numTriangles(), 3u);
  EXPECT_EQ(tri(m, 2), (std::vector<int32_t>{0, 3, 4}));
}

TEST(IoObj, AllCornerFormsAndNegativeIndicesResolveToTheSameVertices) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nvn 0 0 1\nvn 1 0 0\nvn 0 1 0\nvn 0 0 -1\n"
      "f 1/1 3/3 2/2\n"
      "f 1//1 2//2 4//4\n"
      "f 1/1/1 4/4/4 3/3/3\n"
      "f -3/-3/-3 -2//-2 -1/-1\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "corners.obj", m, info).ok());
  ASSERT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 2, 1}));
  EXPECT_EQ(tri(m, 1), (std::vector<int32_t>{0, 1, 3}));
  EXPECT_EQ(tri(m, 2), (std::vector<int32_t>{0, 3, 2}));
  EXPECT_EQ(tri(m, 3), (std::vector<int32_t>{1, 2, 3}));
}

TEST(IoObj, NegativeIndicesAreRelativeToTheVerticesReadSoFar) {
  // Each triangle defines its own three vertices and refers to them as -3 -2 -1.
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
      "v 5 0 0\nv 6 0 0\nv 5 1 0\nf -3 -2 -1\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "rel.obj", m, info).ok());
  ASSERT_EQ(m.numTriangles(), 2u);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 1, 2}));
  EXPECT_EQ(tri(m, 1), (std::vector<int32_t>{3, 4, 5}));
}

TEST(IoObj, CrlfLineEndingsAndMissingFinalNewlineAreAccepted) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 0 0 1\r\nf 1 3 2\r\nf 1 2 4\r\nf 1 4 3\r\nf 2 3 4",
                       "crlf.obj", m, info)
                  .ok());
  EXPECT_EQ(m.numVertices(), 4u);
  ASSERT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(tri(m, 3), (std::vector<int32_t>{1, 2, 3}));
}

TEST(IoObj, CommentsGroupsMaterialsLinesAndPointsAreIgnored) {
  const std::string text =
      "# made by hand\nmtllib a.mtl\no thing\ng part\ns 1\nusemtl red\n"
      "v 0 0 0 1\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\nv 0 0 1 # trailing comment\n"
      "l 1 2\np 3\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "other.obj", m, info).ok());
  EXPECT_EQ(m.numVertices(), 4u);
  EXPECT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(m.position(1), (Vec3{1, 0, 0}));
}

TEST(IoObj, FacesMayReferToVerticesDefinedLater) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "late.obj", m, info).ok());
  EXPECT_EQ(m.numTriangles(), 1u);
}

TEST(IoObj, ObjContentIsDetectedWithoutAnExtension) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(kTetraObj, "", m, info).ok());
  EXPECT_EQ(info.format, "obj");
}

TEST(IoOff, QuadCubeWithCommentsIsFanTriangulated) {
  const std::string text =
      "OFF\n# a cube\n8 6 12\n"
      "-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "cube.off", m, info).ok());
  EXPECT_EQ(info.format, "off");
  EXPECT_EQ(m.numVertices(), 8u);
  ASSERT_EQ(m.numTriangles(), 12u);
  EXPECT_EQ(info.fileFaces, 6);
  EXPECT_EQ(tri(m, 1), (std::vector<int32_t>{0, 2, 1}));
}

TEST(IoOff, ColoursAfterCoordinatesAndIndicesAreIgnored) {
  const std::string text =
      "COFF\n4 4 6\n"
      "0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n0 0 1 9 9 9 255\n"
      "3 0 2 1 1.0 0.0 0.0\n3 0 1 3 0 1 0\n3 0 3 2 0 0 1 1\n3 1 2 3\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "c.off", m, info).ok());
  EXPECT_EQ(m.numVertices(), 4u);
  ASSERT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(m.position(3), (Vec3{0, 0, 1}));
  EXPECT_EQ(tri(m, 2), (std::vector<int32_t>{0, 3, 2}));
}

TEST(IoOff, CountsOnTheKeywordLineAndNoffAndHomogeneous4Off) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "a.off", m, info).ok());
  EXPECT_EQ(m.numTriangles(), 1u);
  ASSERT_TRUE(readText("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "n.off", m, info).ok());
  EXPECT_EQ(m.numTriangles(), 1u);
  ASSERT_TRUE(readText("4OFF\n3 1 0\n0 0 0 2\n2 0 0 2\n0 4 0 2\n3 0 1 2\n", "h.off", m, info).ok());
  EXPECT_EQ(m.position(2), (Vec3{0, 2, 0}));
}

TEST(IoPly, AsciiCubeWithExtraPropertiesAndElementsSkipsThem) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment made by hand\n"
      "element vertex 8\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "element face 6\nproperty uchar flags\nproperty list uchar int vertex_indices\nproperty float quality\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
      "end_header\n"
      "-1 -1 -1 1\n1 -1 -1 2\n1 1 -1 3\n-1 1 -1 4\n-1 -1 1 5\n1 -1 1 6\n1 1 1 7\n-1 1 1 8\n"
      "0 4 0 3 2 1 0.5\n0 4 4 5 6 7 0.5\n0 4 0 1 5 4 0.5\n0 4 1 2 6 5 0.5\n0 4 2 3 7 6 0.5\n0 4 3 0 4 7 0.5\n"
      "0 1\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "cube.ply", m, info).ok()) << readText(text, "cube.ply", m, info).message;
  EXPECT_EQ(info.format, "ply");
  EXPECT_EQ(m.numVertices(), 8u);
  ASSERT_EQ(m.numTriangles(), 12u);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 3, 2}));
  EXPECT_EQ(m.position(6), (Vec3{1, 1, 1}));
}

TEST(IoPly, VertexIndexNameAndCrlfHeaderAreAccepted) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
      "element face 1\r\nproperty list uint8 uint32 vertex_index\r\nend_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 "
      "2\r\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "t.ply", m, info).ok());
  EXPECT_EQ(m.numTriangles(), 1u);
}

const char* kTetraAsciiStl =
    "solid tetra\n"
    "  facet normal 0 0 -1\n    outer loop\n      vertex 0 0 0\n      vertex 0 1 0\n      vertex 1 0 0\n"
    "    endloop\n  endfacet\n"
    "  facet normal 0 -1 0\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 0 1\n"
    "    endloop\n  endfacet\n"
    "  facet normal -1 0 0\n    outer loop\n      vertex 0 0 0\n      vertex 0 0 1\n      vertex 0 1 0\n"
    "    endloop\n  endfacet\n"
    "endsolid tetra\n"
    "solid second\n"
    "  facet normal 1 1 1\n    outer loop\n      vertex 1 0 0\n      vertex 0 1 0\n      vertex 0 0 1\n"
    "    endloop\n  endfacet\n"
    "endsolid second\n";

TEST(IoStl, AsciiTetrahedronInTwoSolidsWeldsToFourVertices) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText(kTetraAsciiStl, "tetra.stl", m, info).ok());
  EXPECT_EQ(info.format, "stl");
  EXPECT_EQ(info.fileVertices, 12);
  EXPECT_EQ(info.fileFaces, 4);
  EXPECT_EQ(info.mergedVertices, 8);
  EXPECT_EQ(m.numVertices(), 4u);
  ASSERT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 1, 2}));
  EXPECT_EQ(tri(m, 3), (std::vector<int32_t>{2, 1, 3}));
}

}  // namespace
}  // namespace toricut

namespace toricut {
namespace {

// ---- bad input: each defect gives its code and names where it is ----

Status readBad(const std::string& text, const std::string& name, const ReadOptions& options = {}) {
  Mesh m;
  ReadInfo info;
  return readText(text, name, m, info, options);
}

void expectFailure(const Status& s, Code code, const std::vector<std::string>& mentions) {
  EXPECT_EQ(s.code, code) << codeName(s.code) << ": " << s.message;
  for (const std::string& word : mentions) EXPECT_NE(s.message.find(word), std::string::npos) << s.message;
}

TEST(IoObjBadInput, IndexZeroIsOutOfRangeNamingTheLine) {
  expectFailure(readBad("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "z.obj"), Code::IndexOutOfRange, {"line 4", "0"});
}

TEST(IoObjBadInput, IndexPastTheLastVertexIsOutOfRangeNamingTheLine) {
  expectFailure(readBad("v 0 0 0\nv 1 0 0\nv 0 1 0\n# c\nf 1 2 3\nf 1 2 4\n", "o.obj"), Code::IndexOutOfRange,
                {"line 6", "4"});
  expectFailure(readBad("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "r.obj"), Code::IndexOutOfRange, {"line 4", "-4"});
}

TEST(IoObjBadInput, FaceWithTwoVerticesIsBadFaceNamingTheLine) {
  expectFailure(readBad("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n", "b.obj"), Code::BadFace,
                {"line 5", "2 vertices"});
}

TEST(IoObjBadInput, NanOrInfCoordinateIsNonFiniteNamingVertexAndLine) {
  expectFailure(readBad("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "n.obj"), Code::NonFinite,
                {"line 2", "vertex 1", "nan"});
  expectFailure(readBad("v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n", "i.obj"), Code::NonFinite, {"line 3", "vertex 2"});
}

TEST(IoObjBadInput, MalformedNumberIsParseErrorNamingTheLine) {
  expectFailure(readBad("v 0 0 0\nv 1 zero 0\n", "p.obj"), Code::ParseError, {"line 2"});
  expectFailure(readBad("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "p.obj"), Code::ParseError, {"line 4"});
}

TEST(IoObjBadInput, CommentOnlyObjIsEmptyAndVerticesOnlyHaveNoTriangles) {
  expectFailure(readBad("# nothing here\n", "e.obj"), Code::EmptyInput, {});
  expectFailure(readBad("v 0 0 0\nv 1 0 0\n", "v.obj"), Code::NoTriangles, {"2 vertices"});
}

TEST(IoObjBadInput, MaxTrianglesIsEnforced) {
  ReadOptions options;
  options.maxTriangles = 3;
  expectFailure(readBad(kTetraObj, "t.obj", options), Code::TooLarge, {"maxTriangles"});
}

TEST(IoOffBadInput, HeaderClaimingHugeCountsIsRefusedBeforeAllocating) {
  expectFailure(readBad("OFF\n3 2147483648 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "h.off"), Code::TooLarge,
                {"2147483648"});
  expectFailure(readBad("OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "h.off"), Code::BadHeader,
                {"2000000000", "bytes"});
}

TEST(IoOffBadInput, EachDefectNamesTheFaceOrVertexAndLine) {
  expectFailure(readBad("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "i.off"), Code::IndexOutOfRange,
                {"face 0", "vertex 3", "line 6"});
  expectFailure(readBad("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "i.off"), Code::IndexOutOfRange, {"face 0"});
  expectFailure(readBad("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "b.off"), Code::BadFace, {"face 0", "line 6"});
  expectFailure(readBad("OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "n.off"), Code::NonFinite,
                {"vertex 1", "line 4"});
  expectFailure(readBad("OFF\n3 2 0\n0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n3 0 1 2\n", "t.off"), Code::Truncated,
                {"1 of 2 faces"});
  expectFailure(readBad("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "t.off"), Code::NoTriangles, {});
}

TEST(IoPlyBadInput, AsciiDefectsNameTheFaceOrVertex) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  expectFailure(readBad(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "i.ply"), Code::IndexOutOfRange, {"face 0", "7"});
  expectFailure(readBad(header + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "b.ply"), Code::BadFace, {"face 0"});
  expectFailure(readBad(header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "n.ply"), Code::NonFinite,
                {"vertex 1", "line 11"});
  expectFailure(readBad(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "t.ply"), Code::Truncated, {"face"});
}

TEST(IoPlyBadInput, HeaderClaimingHugeCountsIsRefusedBeforeAllocating) {
  const std::string huge =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2147483648\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expectFailure(readBad(huge, "h.ply"), Code::TooLarge, {"2147483648"});
  const std::string many =
      "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n0 0 0\n";
  expectFailure(readBad(many, "m.ply"), Code::BadHeader, {"1000000000", "bytes"});
  expectFailure(readBad("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "x.ply"),
                Code::BadHeader, {"x, y and z"});
  expectFailure(readBad("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "x.ply"), Code::BadHeader,
                {"end_header"});
}

TEST(IoStlBadInput, AsciiLoopWithTwoVerticesIsBadFace) {
  expectFailure(readBad("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n"
                        "endsolid s\n",
                        "b.stl"),
                Code::BadFace, {"facet 0", "line 6"});
  expectFailure(readBad("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 nan 0\nendloop\n"
                        "endfacet\nendsolid s\n",
                        "n.stl"),
                Code::NonFinite, {"vertex 2", "line 6"});
}

TEST(IoDetect, EmptyBufferIsEmptyInput) {
  Mesh m;
  ReadInfo info;
  EXPECT_EQ(readMesh(nullptr, 0, "a.obj", {}, m, info).code, Code::EmptyInput);
  const uint8_t byte = 0;
  EXPECT_EQ(readMesh(&byte, 0, "a.stl", {}, m, info).code, Code::EmptyInput);
}

TEST(IoDetect, PngNamedObjIsUnknownFormat) {
  std::string png = "\x89PNG\r\n\x1a\n";
  png.append(std::string("\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0", 21));
  png.append(200, '\x7f');
  for (const char* name : {"image.obj", "image.ply", "image.off", "image.gltf", "image.glb", "image"})
    expectFailure(readBad(png, name), Code::UnknownFormat, {"not an OBJ"});
}

TEST(IoDetect, ContentWinsOverAMisleadingExtensionWithAWarning) {
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "really.obj", m, info).ok());
  EXPECT_EQ(info.format, "off");
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_NE(info.warnings[0].find(".obj"), std::string::npos);
}

TEST(IoDetect, InputOverMaxBytesIsTooLarge) {
  ReadOptions options;
  options.maxBytes = 10;
  expectFailure(readBad(kTetraObj, "t.obj", options), Code::TooLarge, {"maxBytes"});
}

TEST(IoDetect, EveryPrefixOfEveryTextSampleIsReadOrRefusedCleanly) {
  const std::string samples[] = {kTetraObj, kTetraAsciiStl,
                                 "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                                 "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"};
  for (const std::string& sample : samples) {
    for (size_t n = 0; n <= sample.size(); ++n) {
      Mesh m;
      ReadInfo info;
      const Status s = readText(sample.substr(0, n), "", m, info);
      if (s.ok()) {
        EXPECT_GT(m.numTriangles(), 0u);
        for (int32_t v : m.triangles) EXPECT_LT(size_t(v), m.numVertices());
      } else {
        EXPECT_FALSE(s.message.empty()) << "prefix " << n;
      }
    }
  }
}

}  // namespace
}  // namespace toricut
