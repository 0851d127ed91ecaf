// infoJson(): read + diagnose + JSON, and every failure as {"ok":false,...}.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "api/api.h"
#include "support/fixtures.h"

namespace toricut {
namespace {

nlohmann::json info(const std::string& text, const std::string& name, const std::string& options = "{}") {
  return nlohmann::json::parse(infoJson(reinterpret_cast<const uint8_t*>(text.data()), text.size(), name, options));
}

const std::string kTetObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(ApiInfo, TetrahedronObjIsReportedAsGenusZero) {
  const nlohmann::json j = info(kTetObj, "tet.obj");
  ASSERT_EQ(j["ok"], true) << j.dump();
  EXPECT_EQ(j["input"]["format"], "obj");
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_EQ(j["faces"], 4);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["decomposable"], false);
  EXPECT_EQ(j["reasonCode"], "genus_zero");
}

TEST(ApiInfo, EmptyOptionsStringMeansDefaults) {
  EXPECT_EQ(info(kTetObj, "tet.obj", ""), info(kTetObj, "tet.obj", "{}"));
}

TEST(ApiInfo, MalformedOptionsAreInvalidArgument) {
  for (const char* options :
       {"{not json", "[1,2]", "{\"weldTolerance\":-1}", "{\"weldTolerance\":\"x\"}", "{\"weldTolerence\":0.1}"}) {
    const nlohmann::json j = info(kTetObj, "tet.obj", options);
    EXPECT_EQ(j["ok"], false) << options;
    EXPECT_EQ(j["code"], "invalid_argument") << options;
    EXPECT_TRUE(j["message"].is_string());
  }
}

TEST(ApiInfo, WeldToleranceMergesNearlyEqualVertices) {
  // Two triangles whose shared edge is off by 1e-9 in one vertex.
  const std::string split = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 1.000000001 0 0\nf 1 2 3\nf 5 4 3\n";
  EXPECT_EQ(info(split, "a.obj")["vertices"], 5);
  EXPECT_EQ(info(split, "a.obj", "{\"weldTolerance\":1e-6}")["vertices"], 4);
  EXPECT_EQ(info(split, "a.obj")["boundaryLoops"], 2);
  EXPECT_EQ(info(split, "a.obj", "{\"weldTolerance\":1e-6}")["boundaryLoops"], 1);
}

TEST(ApiInfo, ReaderErrorsComeBackAsCodes) {
  EXPECT_EQ(info("", "empty.obj")["code"], "empty_input");
  const nlohmann::json j = info("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "index.obj");
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["code"], "index_out_of_range");
}

TEST(ApiInfo, NonManifoldInputIsAReportNotAnError) {
  const nlohmann::json j = info("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", "fin.obj");
  ASSERT_EQ(j["ok"], true);
  EXPECT_EQ(j["nonManifoldEdges"]["count"], 1);
  EXPECT_EQ(j["decomposable"], false);
  EXPECT_EQ(j["reasonCode"], "non_manifold_edge");
  EXPECT_TRUE(j["genus"].is_null());
}

TEST(ApiInfo, FileAndBufferGiveTheSameDocument) {
  const std::string path = testing::cgalMesh("eight.off");
  TORICUT_REQUIRE_CGAL(path);
  const std::vector<uint8_t> bytes = testing::readBytes(path);
  const std::string fromBuffer = infoJson(bytes.data(), bytes.size(), path, "{}");
  EXPECT_EQ(infoJsonFromFile(path, "{}"), fromBuffer);
  EXPECT_EQ(nlohmann::json::parse(fromBuffer)["genus"], 2);
}

}  // namespace
}  // namespace toricut
