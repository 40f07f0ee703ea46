// SPDX-License-Identifier: Apache-2.0
// glTF cages (scene/gltf_subdiv.h): a primitive whose extras ask for "glint_subdiv" is the same
// subdiv shape as the JSON cage it describes (its fanned quads regrouped, its split vertices
// welded, TEXCOORD_0 face-varying), pixel for pixel and uv for uv; bad extras are errors at
// their JSON pointer.
#include "gltf_writer.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

using glint::test::GltfWriter;

// The cube [-1, 1]^3 as subdiv_test.cpp's cage: six quads, counter-clockwise from outside.
const int kCubeIndices[24] = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                              3, 7, 6, 2, 0, 4, 7, 3, 1, 2, 6, 5};
const float kCubeVertices[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                   {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
// Each face's chart in glTF's convention (v down): face f at [f/6, (f+1)/6] x [0, 1].
float chartU(int corner, int face) {
    return (float(face) + (corner == 1 || corner == 2)) / 6;
}
float chartV(int corner) {
    return corner >= 2 ? 0.f : 1.f;
}

// The cube as a viewer sees it: 24 vertices (each face its own four, as glTF splits them for
// normals and uvs), each quad the two triangles of a fan, with per-face uv charts.
GltfWriter cubeGltf(const nlohmann::json& request, std::vector<uint32_t> indices = {}) {
    GltfWriter w;
    std::vector<float> xyz, uv;
    for (int c = 0; c < 24; ++c) {
        const float* p = kCubeVertices[kCubeIndices[c]];
        xyz.insert(xyz.end(), {p[0], p[1], p[2]});
        uv.insert(uv.end(), {chartU(c % 4, c / 4), chartV(c % 4)});
    }
    if (indices.empty())
        for (uint32_t f = 0; f < 6; ++f)
            indices.insert(indices.end(),
                           {4 * f, 4 * f + 1, 4 * f + 2, 4 * f, 4 * f + 2, 4 * f + 3});
    int position = w.positions(xyz);
    int texcoord = w.data(uv, GltfWriter::kFloat, "VEC2", 2);
    int index = w.indices(indices);
    nlohmann::json pbr = {
        {"baseColorFactor", {0.8, 0.7, 0.6, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}};
    nlohmann::json material = {{"pbrMetallicRoughness", pbr}};
    w.json["materials"] = nlohmann::json::array({material});
    nlohmann::json attributes = {{"POSITION", position}, {"TEXCOORD_0", texcoord}};
    nlohmann::json primitive = {{"attributes", attributes},
                                {"indices", index},
                                {"material", 0},
                                {"extras", {{"glint_subdiv", request}}}};
    nlohmann::json mesh = {{"primitives", nlohmann::json::array({primitive})}};
    w.json["meshes"].push_back(mesh);
    w.node({{"mesh", 0}});
    w.scene({0});
    return w;
}

const char* kSceneHead = R"({"render": {"resolution": [64, 48], "spp": 4, "threads": 1},
  "camera": {"type": "perspective", "position": [3.2, 2.6, 4.1], "look_at": [0, 0, 0]},
  "integrator": {"type": "path", "max_depth": 3},
  "lights": [{"type": "point", "position": [4, 6, 5], "colour": [30, 30, 30],
              "inverse_square": true}],
  )";

class GltfSubdiv : public ::testing::Test {
  protected:
    void SetUp() override { dir_ = glint::test::makeTempDir(); }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    glint::SceneDescription placed(GltfWriter w) {
        w.writeGltf(dir_ + "/cube.gltf");
        return glint::test::loadScene(
            kSceneHead + std::string(R"("shapes": [{"type": "gltf", "file": "cube.gltf"}]})"),
            dir_);
    }
    std::string error(const nlohmann::json& request, std::vector<uint32_t> indices = {}) {
        return glint::test::errorOf([&] { placed(cubeGltf(request, std::move(indices))); });
    }

    std::string dir_;
};

TEST_F(GltfSubdiv, RendersAsTheEquivalentJsonCage) {
    const nlohmann::json request = {{"face_sizes", {4, 4, 4, 4, 4, 4}},
                                    {"rate", 8},
                                    // The +z face's edges, by the glTF vertices 4 to 7.
                                    {"creases", {4, 5, 5, 6, 6, 7, 7, 4}},
                                    {"crease_sharpness", {2}}};
    glint::SceneDescription gltfDesc = placed(cubeGltf(request));

    // The cage the importer must make: the 24 glTF vertices welded to 8, numbered as they
    // first appear among the glTF vertices; the uvs per face corner, v turned up.
    int cageOf[8];
    std::fill(std::begin(cageOf), std::end(cageOf), -1);
    std::string positions, indices, uvs, uvIndices;
    int next = 0;
    for (int c = 0; c < 24; ++c) {
        int v = kCubeIndices[c];
        if (cageOf[v] < 0) {
            cageOf[v] = next++;
            const float* p = kCubeVertices[v];
            positions += (positions.empty() ? "[" : ", [") + std::to_string(p[0]) + ", " +
                         std::to_string(p[1]) + ", " + std::to_string(p[2]) + "]";
        }
    }
    for (int c = 0; c < 24; ++c) {
        std::string sep = c ? ", " : "";
        indices += sep + std::to_string(cageOf[kCubeIndices[c]]);
        char uv[64];
        std::snprintf(uv, sizeof uv, "%s%.9g, %.9g", sep.c_str(), double(chartU(c % 4, c / 4)),
                      1 - double(chartV(c % 4)));
        uvs += uv;
        uvIndices += sep + std::to_string(c);
    }
    auto cage = [&](int a, int b) {
        return std::to_string(cageOf[kCubeIndices[a]]) + ", " +
               std::to_string(cageOf[kCubeIndices[b]]);
    };
    std::string json = kSceneHead + std::string(R"("materials": [{"name": "m", "type": "pbr",
        "base_colour": [0.8, 0.7, 0.6], "metallic": 0, "roughness": 1, "alpha": 1,
        "alpha_cutoff": 0.5, "alpha_mode": "opaque", "ior": 1.5, "transmission": 0,
        "specular": 1, "specular_colour": [1, 1, 1], "emissive": [0, 0, 0],
        "emissive_strength": 1}],
      "shapes": [{"type": "subdiv", "material": "m", "rate": 8, "positions": [)") +
                       positions + R"(], "face_sizes": [4, 4, 4, 4, 4, 4], "indices": [)" +
                       indices + R"(], "uvs": [)" + uvs + R"(], "uv_indices": [)" + uvIndices +
                       R"(], "creases": [)" + cage(4, 5) + ", " + cage(5, 6) + ", " + cage(6, 7) +
                       ", " + cage(7, 4) + R"(], "crease_sharpness": [2]}]})";
    glint::SceneDescription jsonDesc = glint::test::loadScene(json, dir_);

    glint::RenderResult fromGltf = glint::test::render(gltfDesc);
    glint::RenderResult fromJson = glint::test::render(jsonDesc);
    int covered = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            glint::Colour a = glint::test::pixel(fromGltf.image, x, y);
            EXPECT_EQ(a, glint::test::pixel(fromJson.image, x, y)) << x << "," << y;
            covered += !a.isBlack();
        }
    EXPECT_GT(covered, 64 * 48 / 8);

    // The same surface and uvs at every hit.
    glint::EmbreeScene a(gltfDesc), b(jsonDesc);
    std::mt19937 rng(4);
    int hits = 0;
    for (int k = 0; k < 500; ++k) {
        glint::Vec3f o = glint::test::randomUnit(rng) * 5.f;
        glint::Ray ray{o, -o};
        glint::SurfaceHit ha, hb;
        ASSERT_TRUE(a.intersect(ray, 1e30f, &ha));
        ASSERT_TRUE(b.intersect(ray, 1e30f, &hb));
        EXPECT_EQ(ha.p, hb.p);
        EXPECT_EQ(ha.uv.x, hb.uv.x);
        EXPECT_EQ(ha.uv.y, hb.uv.y);
        ++hits;
    }
    EXPECT_EQ(hits, 500);
    // The uvs are the charts' (face f's u in [f/6, (f+1)/6]), not the faces' own (u, v).
    glint::SurfaceHit top;
    ASSERT_TRUE(a.intersect({{0.5f, 0.25f, 5}, {0, 0, -1}}, 1e30f, &top));
    EXPECT_GT(top.uv.x, 1.f / 6);
    EXPECT_LT(top.uv.x, 2.f / 6);
}

TEST_F(GltfSubdiv, TrueMakesATriangleCageAndFalseAMesh) {
    glint::SceneDescription cage = placed(cubeGltf(true));
    ASSERT_EQ(cage.shapes.size(), 1u);
    EXPECT_EQ(cage.shapes[0].typeName, "subdiv");
    glint::SceneDescription mesh = placed(cubeGltf(false));
    EXPECT_EQ(mesh.shapes[0].typeName, "mesh");
    // The mesh is the flat cube; a cage of its twelve triangles is a smooth surface inside it
    // (Catmull-Clark weights are positive: the limit lies in the cage's hull), off the face.
    glint::EmbreeScene cageAccel(cage), meshAccel(mesh);
    glint::SurfaceHit onCage, onMesh;
    ASSERT_TRUE(cageAccel.intersect({{0.1f, 0.1f, 5}, {0, 0, -1}}, 1e30f, &onCage));
    ASSERT_TRUE(meshAccel.intersect({{0.1f, 0.1f, 5}, {0, 0, -1}}, 1e30f, &onMesh));
    EXPECT_EQ(onMesh.p.z, 1.f);
    EXPECT_LT(onCage.p.z, 1.f - onCage.pError.z);
    EXPECT_GT(onCage.p.z, 0.f);
}

TEST_F(GltfSubdiv, BadExtrasAreErrorsAtTheirPointer) {
    auto expect = [](const std::string& e, const std::string& at, const std::string& what) {
        EXPECT_NE(e.find("cube.gltf"), std::string::npos) << e;
        EXPECT_NE(e.find("at /meshes/0/primitives/0/extras/glint_subdiv" + at), std::string::npos)
            << e;
        EXPECT_NE(e.find(what), std::string::npos) << e;
    };
    expect(error("yes"), "", "must be true, false or an object");
    expect(error({{"rates", 4}}), "/rates", "is not one of the subdiv parameters");
    expect(error({{"rate", "fine"}}), "/rate", "must be a number");
    expect(error({{"face_sizes", {4, 4, 4, 4, 4, 5}}}), "/face_sizes",
           "face 5 needs 3 triangles from triangle 10, but the primitive has 12");
    expect(error({{"face_sizes", {4, 4, 4, 4, 4}}}), "/face_sizes",
           "the faces use 10 of the primitive's 12 triangles");
    expect(error({{"face_sizes", {4, 4, 4, 4, 4, 4}}},
                 {0,  1,  2,  2,  3,  0,  4,  5,  6,  4,  6,  7,  8,  9,  10, 8,  10, 11,
                  12, 13, 14, 12, 14, 15, 16, 17, 18, 16, 18, 19, 20, 21, 22, 20, 22, 23}),
           "/face_sizes", "face 0: triangle 1 does not continue the fan of triangle 0");
    expect(error({{"creases", {0, 99}}}), "/creases/1", "names vertex 99");
    expect(error({{"holes", {-1}}}), "/holes/0", "must be a whole number");
    // Values the shape refuses are its errors, naming the parameter, in the file.
    std::string rate = error({{"rate", 0}});
    EXPECT_NE(rate.find("cube.gltf"), std::string::npos) << rate;
    EXPECT_NE(rate.find("parameter 'rate' of 'subdiv'"), std::string::npos) << rate;
}

}  // namespace
