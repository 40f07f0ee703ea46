// SPDX-License-Identifier: Apache-2.0
// The glTF importer on the shared sample models (skipped when ../shared is absent) and on small
// files written here with known values: counts, node transforms, instancing, accessors of every
// kind, cameras, lights, defaults and warnings.
#include "gltf_writer.h"
#include "scene/gltf_load.h"
#include "scene/gltf_objects.h"
#include "test_support.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace {

namespace fs = std::filesystem;
using glint::Vec3d;
using glint::Vec3f;
using glint::test::GltfWriter;

const std::string kShared = std::string(GLINT_SOURCE_DIR) + "/../shared/gltf/";

// The path of a shared sample model, or "" when ../shared is not there.
std::string shared(const std::string& model) {
    std::string path = kShared + model;
    return fs::exists(path) ? path : std::string();
}

// `var` is the name of the variable declared, which parentheses would turn into an expression.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define SHARED_MODEL(var, model)     \
    std::string var = shared(model); \
    if (var.empty()) GTEST_SKIP() << "../shared/gltf is absent: needs " << kShared << model
// NOLINTEND(bugprone-macro-parentheses)

glint::SceneDescription load(const std::string& path, glint::SceneOverrides o = {}) {
    o.renderSpace = glint::RenderSpace::World;  // placements as the file composes them
    return glint::loadScene(path, glint::test::host(), o);
}

const glint::TriangleMesh& meshOf(const glint::ShapeRecord& rec) {
    const glint::TriangleMesh* mesh = rec.shape->nativeGeometry().mesh;
    if (!mesh) throw std::runtime_error("the shape is not a triangle mesh");
    return *mesh;
}

Vec3d worldPosition(const glint::ShapeRecord& rec, size_t placement, size_t vertex) {
    return rec.placements[placement].renderFromObject.point(Vec3d(meshOf(rec).positions[vertex]));
}

class Gltf : public ::testing::Test {
  protected:
    void SetUp() override { dir_ = glint::test::makeTempDir(); }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(GltfWriter& w, const std::string& name = "model.gltf") {
        std::string path = dir_ + "/" + name;
        w.writeGltf(path);
        return path;
    }
    std::string dir_;
};

TEST_F(Gltf, BoxCountsAndRootMatrix) {
    SHARED_MODEL(gltf, "Box/glTF/Box.gltf");
    for (const std::string& path : {gltf, shared("Box/glTF-Binary/Box.glb")}) {
        glint::SceneDescription s = load(path);
        ASSERT_EQ(s.shapes.size(), 1u) << path;
        const glint::TriangleMesh& mesh = meshOf(s.shapes[0]);
        EXPECT_EQ(mesh.positions.size(), 24u);
        EXPECT_EQ(mesh.triangleCount(), 12u);
        EXPECT_EQ(mesh.normals.size(), 24u);
        // The root's column-major matrix turns Z-up into Y-up: (x, y, z) -> (x, z, -y). Read
        // row-major it would be (x, -z, y).
        size_t v = 0;
        while (mesh.positions[v].y == mesh.positions[v].z) ++v;
        Vec3d p(mesh.positions[v]);
        EXPECT_EQ(worldPosition(s.shapes[0], 0, v), Vec3d(p.x, p.z, -p.y)) << path;
        EXPECT_EQ(s.integratorType, "path");
    }
}

TEST_F(Gltf, TriangleWithoutIndices) {
    SHARED_MODEL(path, "TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf");
    glint::SceneDescription s = load(path);
    ASSERT_EQ(s.shapes.size(), 1u);
    const glint::TriangleMesh& mesh = meshOf(s.shapes[0]);
    EXPECT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(mesh.positions[1], Vec3f(1, 0, 0));
}

// EXT_mesh_gpu_instancing: one box, 125 placements, each T * R * S of its instance's accessors
// (read here straight from the buffer, independently of the importer).
TEST_F(Gltf, SimpleInstancingIsOneAssetPlacedPerInstance) {
    SHARED_MODEL(path, "SimpleInstancing/glTF/SimpleInstancing.gltf");
    glint::SceneDescription s = load(path);
    ASSERT_EQ(s.shapes.size(), 1u);
    ASSERT_EQ(s.shapes[0].placements.size(), 125u);
    glint::EmbreeScene accel(s);
    EXPECT_EQ(accel.sharedMeshes(), 1);
    EXPECT_EQ(accel.instances(), 125);

    nlohmann::json j = nlohmann::json::parse(glint::test::readFile(path));
    std::string bin = glint::test::readFile(fs::path(path).parent_path().string() + "/" +
                                            j["buffers"][0]["uri"].get<std::string>());
    auto element = [&](int accessor, size_t i, size_t n) {
        const nlohmann::json& a = j["accessors"][accessor];
        const nlohmann::json& bv = j["bufferViews"][a["bufferView"].get<int>()];
        size_t offset = bv.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0)) +
                        i * n * sizeof(float);
        std::vector<double> out(n);
        for (size_t k = 0; k < n; ++k) {
            float f;
            std::memcpy(&f, bin.data() + offset + k * sizeof(float), sizeof f);
            out[k] = f;
        }
        return out;
    };
    const nlohmann::json& attrs =
        j["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"];
    size_t instance = 37, vertex = 5;
    std::vector<double> t = element(attrs["TRANSLATION"], instance, 3),
                        q = element(attrs["ROTATION"], instance, 4),
                        sc = element(attrs["SCALE"], instance, 3);
    double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    glint::Transform expected =
        glint::Transform::translate({t[0], t[1], t[2]}) *
        glint::Transform::rotate(2 * std::acos(q[3] / len) * 180 / glint::kPiD,
                                 {q[0], q[1], q[2]}) *
        glint::Transform::scale({sc[0], sc[1], sc[2]});
    Vec3d p = worldPosition(s.shapes[0], instance, vertex);
    Vec3d e = expected.point(Vec3d(meshOf(s.shapes[0]).positions[vertex]));
    EXPECT_LT(glint::length(p - e), 1e-9) << p.x << " " << p.y << " " << p.z;
    EXPECT_GT(glint::length(e - worldPosition(s.shapes[0], 0, vertex)), 0.5);
}

// Cameras.gltf: camera 0 is perspective (yfov 0.7, aspect 1), camera 1 orthographic
// (xmag = ymag = 1), both on nodes at (0.5, 0.5, 3) looking down -Z.
TEST_F(Gltf, CamerasModel) {
    SHARED_MODEL(path, "Cameras/glTF/Cameras.gltf");
    glint::SceneDescription s = load(path);
    EXPECT_EQ(s.render.width, 480);
    EXPECT_EQ(s.render.height, 480);
    int w = s.render.width, h = s.render.height;
    glint::Ray centre = s.camera->generateRay({0.5f * float(w), 0.5f * float(h)}, w, h);
    EXPECT_NEAR(centre.o.x, 0.5f, 1e-6f);
    EXPECT_NEAR(centre.o.y, 0.5f, 1e-6f);
    EXPECT_NEAR(centre.o.z, 3.0f, 1e-6f);
    EXPECT_NEAR(centre.d.z, -1.0f, 1e-6f);
    // The top edge of the image is yfov / 2 above the axis: yfov is vertical, in radians.
    glint::Ray top = s.camera->generateRay({0.5f * float(w), 0}, w, h);
    EXPECT_NEAR(top.d.y / -top.d.z, std::tan(0.35), 1e-5);

    glint::SceneOverrides second;
    second.camera = "1";
    glint::SceneDescription o = load(path, second);
    glint::Ray otop = o.camera->generateRay({0.5f * float(w), 0}, w, h);
    EXPECT_NEAR(otop.d.z, -1.0f, 1e-6f);
    EXPECT_NEAR(otop.o.y, 0.5f + 1.0f, 1e-5f);  // ymag is half the height

    glint::SceneOverrides missing;
    missing.camera = "7";
    EXPECT_EQ(
        glint::test::errorOf([&] { load(path, missing); }),
        "<command line --camera>: error: no camera '7' is placed in " + path + " (placed: 0, 1)");
}

TEST_F(Gltf, CameraChoiceIsRefusedForJsonScenes) {
    std::string scene = dir_ + "/s.json";
    glint::test::writeFile(scene, R"({"camera": {"type": "perspective"},
      "shapes": [{"type": "sphere"}]})");
    glint::SceneOverrides o;
    o.camera = "0";
    EXPECT_NE(glint::test::errorOf([&] { load(scene, o); }).find("--camera applies to glTF"),
              std::string::npos);
}

TEST_F(Gltf, SparseAccessorReplacesElements) {
    GltfWriter w;
    int base = w.view(std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    int p = w.accessor(base, GltfWriter::kFloat, 4, "VEC3");
    w.json["accessors"][p]["sparse"] = {
        {"count", 2},
        {"indices",
         {{"bufferView", w.view(std::vector<uint16_t>{1, 3})},
          {"componentType", GltfWriter::kUnsignedShort}}},
        {"values", {{"bufferView", w.view(std::vector<float>{5, 0, 0, 0, 7, 0})}}}};
    // A sparse accessor without a buffer view is zeros where it gives no value.
    int n = w.accessor(-1, GltfWriter::kFloat, 4, "VEC3");
    w.json["accessors"][n]["sparse"] = {
        {"count", 1},
        {"indices",
         {{"bufferView", w.view(std::vector<uint8_t>{2, 0, 0, 0})},
          {"componentType", GltfWriter::kUnsignedByte}}},
        {"values", {{"bufferView", w.view(std::vector<float>{0, 0, 1})}}}};
    int i = w.indices({0, 1, 2, 0, 2, 3});
    w.node({{"mesh", w.mesh(p, i, {{"attributes", {{"POSITION", p}, {"NORMAL", n}}}})}});
    w.scene({0});
    glint::SceneDescription s = load(write(w));
    const glint::TriangleMesh& mesh = meshOf(s.shapes[0]);
    EXPECT_EQ(mesh.positions, (std::vector<Vec3f>{{0, 0, 0}, {5, 0, 0}, {1, 1, 0}, {0, 7, 0}}));
    // Zero normals cannot be shaded with: the mesh falls back to geometric normals, so the
    // sparse normal shows only through the count check having passed.
    EXPECT_TRUE(mesh.normals.empty());
}

// KHR_mesh_quantization: normalised shorts and bytes, interleaved in one strided buffer view.
TEST_F(Gltf, NormalizedInterleavedAttributes) {
    struct Vertex {
        int16_t p[3];
        int16_t pad;
        int8_t n[3];
        int8_t pad2;
        uint8_t uv[2];
        uint8_t pad3[2];
    };
    static_assert(sizeof(Vertex) == 16);
    std::vector<Vertex> v = {{{32767, 0, -32768}, 0, {0, 127, 0}, 0, {255, 0}, {0, 0}},
                             {{0, 32767, 0}, 0, {0, 127, 0}, 0, {0, 255}, {0, 0}},
                             {{-16384, 0, 0}, 0, {-128, 0, 0}, 0, {51, 102}, {0, 0}}};
    GltfWriter w;
    int view = w.view(v, sizeof(Vertex));
    int p = w.accessor(view, GltfWriter::kShort, 3, "VEC3", 0, true);
    int n = w.accessor(view, GltfWriter::kByte, 3, "VEC3", 8, true);
    int uv = w.accessor(view, GltfWriter::kUnsignedByte, 3, "VEC2", 12, true);
    int i = w.data(std::vector<uint8_t>{0, 1, 2}, GltfWriter::kUnsignedByte, "SCALAR", 1);
    w.node(
        {{"mesh",
          w.mesh(p, i, {{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", uv}}}})}});
    w.scene({0});
    glint::SceneDescription s = load(write(w));
    const glint::TriangleMesh& mesh = meshOf(s.shapes[0]);
    // -32768 clamps to -1; -16384 / 32767 is just under a half.
    EXPECT_EQ(mesh.positions[0], Vec3f(1, 0, -1));
    EXPECT_EQ(mesh.positions[1], Vec3f(0, 1, 0));
    EXPECT_EQ(mesh.positions[2], Vec3f(float(-16384.0 / 32767.0), 0, 0));
    EXPECT_EQ(mesh.normals[0], Vec3f(0, 1, 0));
    EXPECT_EQ(mesh.normals[2], Vec3f(-1, 0, 0));
    // glTF's v runs down the image, Glint's (OBJ's) up: v' = 1 - v.
    auto uvOf = [&](size_t k) { return std::vector<float>{mesh.uvs[k].x, mesh.uvs[k].y}; };
    EXPECT_EQ(uvOf(0), (std::vector<float>{1, 1}));
    EXPECT_EQ(uvOf(1), (std::vector<float>{0, 0}));
    EXPECT_EQ(uvOf(2), (std::vector<float>{float(51.0 / 255.0), float(1 - 102.0 / 255.0)}));
}

// Parent T * S, child R, composed in double; the mesh used by two nodes is one asset.
TEST_F(Gltf, NodeHierarchyAndSharedMesh) {
    GltfWriter w = GltfWriter::triangle();
    double h = std::sqrt(0.5);
    w.json["nodes"][0] = {{"mesh", 0}, {"rotation", {0, h, 0, h}}};  // 90 degrees about +Y
    w.node({{"translation", {1, 2, 3}}, {"scale", {2, 2, 2}}, {"children", {0}}});
    w.node({{"mesh", 0}, {"translation", {0, 0, -10}}});
    w.scene({1, 2});
    glint::SceneDescription s = load(write(w));
    ASSERT_EQ(s.shapes.size(), 1u);
    ASSERT_EQ(s.shapes[0].placements.size(), 2u);
    // Vertex 1 is (1, 0, 0): rotated to (0, 0, -1), scaled to (0, 0, -2), moved to (1, 2, 1).
    Vec3d p = worldPosition(s.shapes[0], 0, 1);
    EXPECT_NEAR(p.x, 1, 1e-15);
    EXPECT_NEAR(p.y, 2, 1e-15);
    EXPECT_NEAR(p.z, 1, 1e-15);
    EXPECT_EQ(worldPosition(s.shapes[0], 1, 1), Vec3d(1, 0, -10));
    glint::EmbreeScene accel(s);
    EXPECT_EQ(accel.sharedMeshes(), 1);
    EXPECT_EQ(accel.instances(), 2);
}

// No camera and no lights: a camera from +Z, 30 degrees up, aimed at the bounds' centre; a
// uniform environment; the path tracer.
TEST_F(Gltf, DefaultsWithoutCameraOrLights) {
    GltfWriter w = GltfWriter::triangle();
    glint::SceneDescription s = load(write(w));
    int width = s.render.width, height = s.render.height;
    glint::Ray r =
        s.camera->generateRay({0.5f * float(width), 0.5f * float(height)}, width, height);
    double up = 30 * glint::kPiD / 180;
    EXPECT_NEAR(r.d.x, 0, 1e-6);
    EXPECT_NEAR(r.d.y, -std::sin(up), 1e-6);
    EXPECT_NEAR(r.d.z, -std::cos(up), 1e-6);
    // The central ray passes through the centre of the triangle's bounds, (0.5, 0.5, 0).
    float t = -r.o.z / r.d.z;
    EXPECT_NEAR(r.o.x + t * r.d.x, 0.5f, 1e-5f);
    EXPECT_NEAR(r.o.y + t * r.d.y, 0.5f, 1e-5f);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_TRUE(s.lights[0]->isInfinite());
    EXPECT_EQ(s.integratorType, "path");
    EXPECT_TRUE(s.warnings.empty());
}

// KHR_lights_punctual in physical units: candela as W/sr falling off as 1/d^2, lux as W/m^2.
TEST_F(Gltf, PunctualLights) {
    GltfWriter w = GltfWriter::triangle();
    double h = std::sqrt(0.5);
    nlohmann::json down = {-h, 0, 0, h};  // -90 degrees about X: local -Z points down
    w.json["extensionsUsed"] = {"KHR_lights_punctual"};
    w.json["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"intensity", 10}, {"color", {1, 0.5, 0.25}}},
        {{"type", "spot"},
         {"intensity", 20},
         {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.4}}}},
        {{"type", "directional"}, {"intensity", 5}, {"name", "sun"}, {"range", 3}}};
    std::vector<int> roots = {0};
    for (int l = 0; l < 3; ++l)
        roots.push_back(w.node({{"translation", {0, 4, 0}},
                                {"rotation", down},
                                {"extensions", {{"KHR_lights_punctual", {{"light", l}}}}}}));
    w.scene(roots);
    glint::SceneDescription s = load(write(w));
    ASSERT_EQ(s.lights.size(), 3u);  // and no environment
    glint::LightSample ls;
    float pi = glint::kPi;
    ASSERT_TRUE(s.lights[0]->sample({0, 0, 0}, {0.5f, 0.5f}, &ls));
    EXPECT_FLOAT_EQ(ls.radiance.r * pi, 10.f / 16);
    EXPECT_FLOAT_EQ(ls.radiance.b * pi, 2.5f / 16);
    ASSERT_TRUE(s.lights[1]->sample({0, 0, 0}, {0.5f, 0.5f}, &ls));  // on the cone's axis
    EXPECT_FLOAT_EQ(ls.radiance.g * pi, 20.f / 16);
    // Outside the outer cone (0.4 rad): dark.
    EXPECT_FALSE(s.lights[1]->sample({4 * std::tan(0.45f), 0, 0}, {0.5f, 0.5f}, &ls) &&
                 ls.radiance.g > 0);
    ASSERT_TRUE(s.lights[2]->sample({0, 0, 0}, {0.5f, 0.5f}, &ls));
    EXPECT_NEAR(ls.wi.y, 1, 1e-6);
    EXPECT_FLOAT_EQ(ls.radiance.g * pi, 5.f);
    EXPECT_EQ(s.warnings, std::vector<std::string>{
                              dir_ + "/model.gltf: warning: light range not applied, the lights "
                                     "fall off as 1/d^2 without a cutoff: 'sun'"});
}

// A mesh of 2^18 vertices and 2^19 triangles: its numbers travel as ParamValue::Numbers (8 bytes
// each), not one ParamValue per number (400 bytes each, 2.6 GB here).
TEST_F(Gltf, LargeMeshImports) {
    constexpr uint32_t kSide = 512;
    std::vector<float> p;
    std::vector<uint32_t> idx;
    p.reserve(kSide * kSide * 3);
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) p.insert(p.end(), {float(x), float(y), 0});
    for (uint32_t y = 0; y + 1 < kSide; ++y)
        for (uint32_t x = 0; x + 1 < kSide; ++x) {
            uint32_t v = y * kSide + x;
            idx.insert(idx.end(), {v, v + 1, v + kSide, v + 1, v + kSide + 1, v + kSide});
        }
    GltfWriter w;
    w.node({{"mesh", w.mesh(w.positions(p), w.indices(idx))}});
    w.scene({0});
    std::string path = dir_ + "/grid.glb";
    w.writeGlb(path);
    auto t0 = std::chrono::steady_clock::now();
    glint::SceneDescription s = load(path);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const glint::TriangleMesh& mesh = meshOf(s.shapes[0]);
    EXPECT_EQ(mesh.positions.size(), size_t(kSide) * kSide);
    EXPECT_EQ(mesh.triangleCount(), 2 * (kSide - 1) * (kSide - 1));
    EXPECT_EQ(mesh.positions[kSide * 300 + 7], Vec3f(7, 300, 0));
    EXPECT_EQ(mesh.indices[6 * 1000 + 2], 1000 / (kSide - 1) * kSide + 1000 % (kSide - 1) + kSide);
    std::printf("imported %zu vertices, %u triangles in %.3f s\n", mesh.positions.size(),
                mesh.triangleCount(), seconds);
}

// The number parameter `name` of `desc`, or its three numbers.
std::vector<double> numbers(const glint::ObjectDesc& desc, const std::string& name) {
    const glint::Param* p = desc.params.find(name);
    if (!p) return {};
    if (p->value.isNumber()) return {p->value.number};
    std::vector<double> out;
    for (size_t i = 0; i < p->value.size(); ++i) out.push_back(p->value.element(i).number);
    return out;
}

// A glTF material is Glint's pbr with its factors and those of KHR_materials_ior,
// _transmission and _emissive_strength; a primitive without one gets glTF's default material.
// {"type": "gltf", "file": ..., "transform": ...} in a JSON scene's shapes: the file's meshes and
// materials join the JSON scene's own, placed by the transform; the JSON scene keeps its camera,
// integrator and lights (no default environment).
TEST_F(Gltf, JsonScenePlacesGltfFiles) {
    GltfWriter w = GltfWriter::triangle();
    write(w);
    std::string scene = dir_ + "/scene.json";
    glint::test::writeFile(scene, R"({
      "camera": {"type": "perspective", "position": [0, 0, 5]},
      "integrator": {"type": "path", "max_depth": 3},
      "materials": [{"name": "grey", "type": "diffuse"}],
      "shapes": [{"type": "sphere", "material": "grey", "radius": 0.5},
                 {"type": "gltf", "file": "model.gltf", "transform": {"translate": [10, 0, 0]}},
                 {"type": "gltf", "file": "model.gltf", "transform": {"scale": 2}}]})");
    glint::SceneDescription s = load(scene);
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.integratorType, "path");
    EXPECT_TRUE(s.lights.empty());
    // The triangle's second vertex, (1, 0, 0) in the file, through each placement.
    EXPECT_EQ(worldPosition(s.shapes[1], 0, 1), Vec3d(11, 0, 0));
    EXPECT_EQ(worldPosition(s.shapes[2], 0, 1), Vec3d(2, 0, 0));
    // Both placements of the file share its material.
    EXPECT_EQ(s.shapes[1].placements[0].material, s.shapes[2].placements[0].material);
    EXPECT_NE(s.shapes[1].placements[0].material, s.shapes[0].placements[0].material);

    glint::test::writeFile(scene, R"({"camera": {"type": "perspective"},
      "shapes": [{"type": "gltf", "file": "model.gltf", "material": "grey"}]})");
    EXPECT_EQ(glint::test::errorOf([&] { load(scene); }),
              scene +
                  ":2:57: error: unknown key \"material\" for a glTF file (known: type, file, "
                  "transform)");
}

TEST_F(Gltf, WithoutTheDefaultEnvironmentOnlyEmittersLight) {
    GltfWriter w = GltfWriter::triangle();
    std::string path = write(w);
    EXPECT_EQ(load(path).lights.size(), 1u);  // the white environment
    glint::SceneOverrides o;
    o.defaultEnvironment = false;
    EXPECT_TRUE(load(path, o).lights.empty());
}

TEST_F(Gltf, MaterialsArePbrWithTheirFactors) {
    GltfWriter w = GltfWriter::triangle();
    w.json["extensionsUsed"] = {"KHR_materials_ior", "KHR_materials_transmission",
                                "KHR_materials_emissive_strength"};
    w.json["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.25, 0.5, 0.75, 1}},
           {"metallicFactor", 0.125},
           {"roughnessFactor", 0.375}}},
         {"emissiveFactor", {1, 0.5, 0}},
         {"extensions",
          {{"KHR_materials_ior", {{"ior", 1.25}}},
           {"KHR_materials_transmission", {{"transmissionFactor", 0.625}}},
           {"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}},
           {"KHR_materials_specular",
            {{"specularFactor", 0.5}, {"specularColorFactor", {1, 2, 0.25}}}}}}}};
    w.json["meshes"][0]["primitives"][0]["material"] = 0;
    w.json["meshes"].push_back(w.json["meshes"][0]);
    w.json["meshes"][1]["primitives"][0].erase("material");
    w.node({{"mesh", 1}, {"translation", {0, 0, -1}}});
    w.scene({0, 1});
    std::string path = write(w);

    tinygltf::Model model = glint::gltf::load(path, {});
    glint::gltf::TextureImporter textures(model, path);
    glint::ObjectDesc m = glint::gltf::materialDesc(model, 0, path, textures);
    EXPECT_EQ(m.type, "pbr");
    EXPECT_EQ(numbers(m, "base_colour"), (std::vector<double>{0.25, 0.5, 0.75}));
    EXPECT_EQ(numbers(m, "metallic"), std::vector<double>{0.125});
    EXPECT_EQ(numbers(m, "roughness"), std::vector<double>{0.375});
    EXPECT_EQ(numbers(m, "ior"), std::vector<double>{1.25});
    EXPECT_EQ(numbers(m, "transmission"), std::vector<double>{0.625});
    EXPECT_EQ(numbers(m, "emissive"), (std::vector<double>{1, 0.5, 0}));
    EXPECT_EQ(numbers(m, "emissive_strength"), std::vector<double>{4});
    EXPECT_EQ(numbers(m, "specular"), std::vector<double>{0.5});
    EXPECT_EQ(numbers(m, "specular_colour"), (std::vector<double>{1, 2, 0.25}));
    glint::ObjectDesc d = glint::gltf::defaultMaterialDesc(path);
    EXPECT_EQ(d.type, "pbr");
    EXPECT_EQ(numbers(d, "base_colour"), (std::vector<double>{1, 1, 1}));
    EXPECT_EQ(numbers(d, "metallic"), std::vector<double>{1});
    EXPECT_EQ(numbers(d, "roughness"), std::vector<double>{1});
    EXPECT_EQ(numbers(d, "emissive"), (std::vector<double>{0, 0, 0}));

    // In the scene: two assets (one per mesh), the first emissive, the second not.
    glint::SceneDescription s = load(path);
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_TRUE(s.shapes[0].placements[0].material->isEmissive());
    EXPECT_FALSE(s.shapes[1].placements[0].material->isEmissive());
}

// KHR_materials_clearcoat: the factors and the three textures, with texCoord,
// KHR_texture_transform and the normal texture's scale read as the core textures' are, reach the
// pbr material; the file loads without a warning.
TEST_F(Gltf, ClearcoatReachesThePbrMaterial) {
    {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(dir_ + "/coat.png");
        ASSERT_TRUE(out);
        const unsigned char px[3] = {255, 128, 0};
        ASSERT_TRUE(out->open(dir_ + "/coat.png", OIIO::ImageSpec(1, 1, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px));
        out->close();
    }
    GltfWriter w = GltfWriter::triangle();
    w.json["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_texture_transform"};
    w.json["images"] = {{{"uri", "coat.png"}}};
    w.json["textures"] = {{{"source", 0}}};
    nlohmann::json offset = {{"KHR_texture_transform", {{"offset", {0.5, 0}}}}};
    nlohmann::json coat = {{"clearcoatFactor", 0.75},
                           {"clearcoatRoughnessFactor", 0.25},
                           {"clearcoatTexture", {{"index", 0}, {"texCoord", 1}}},
                           {"clearcoatRoughnessTexture", {{"index", 0}, {"extensions", offset}}},
                           {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}};
    w.json["materials"] = {{{"extensions", {{"KHR_materials_clearcoat", coat}}}}};
    w.json["meshes"][0]["primitives"][0]["material"] = 0;
    std::string path = write(w);

    tinygltf::Model model = glint::gltf::load(path, {});
    glint::gltf::TextureImporter textures(model, path);
    glint::ObjectDesc m = glint::gltf::materialDesc(model, 0, path, textures);
    EXPECT_EQ(numbers(m, "clearcoat"), std::vector<double>{0.75});
    EXPECT_EQ(numbers(m, "clearcoat_roughness"), std::vector<double>{0.25});
    EXPECT_EQ(numbers(m, "clearcoat_normal_scale"), std::vector<double>{0.5});
    auto texture = [&](const char* name) -> const glint::ObjectDesc& {
        const glint::Param* p = m.params.find(name);
        if (!p || !p->value.isObject()) throw std::runtime_error(std::string("no ") + name);
        return *p->value.object;
    };
    for (const char* name :
         {"clearcoat_texture", "clearcoat_roughness_texture", "clearcoat_normal_texture"}) {
        const glint::ObjectDesc& t = texture(name);
        EXPECT_EQ(t.type, "image") << name;
        const glint::Param* space = t.params.find("colour_space");
        ASSERT_TRUE(space) << name;
        EXPECT_EQ(space->value.string, "raw") << name;
    }
    EXPECT_EQ(numbers(texture("clearcoat_texture"), "uv_set"), std::vector<double>{1});
    EXPECT_TRUE(numbers(texture("clearcoat_roughness_texture"), "uv_set").empty());
    EXPECT_EQ(numbers(texture("clearcoat_roughness_texture"), "uv_offset"),
              (std::vector<double>{0.5, 0}));

    // The triangle has no TEXCOORD_1: in the scene the coat's texture uses the first set.
    w.json["materials"][0]["extensions"]["KHR_materials_clearcoat"]["clearcoatTexture"].erase(
        "texCoord");
    glint::SceneDescription s = load(write(w));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_NE(s.shapes[0].placements[0].material->flags() & glint::BsdfFlags::Glossy,
              glint::BsdfFlags::None);
}

// Every unsupported feature is one warning line naming it, however often it occurs.
TEST_F(Gltf, UnsupportedFeaturesWarnOncePerFile) {
    GltfWriter w = GltfWriter::triangle();
    int p = w.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    nlohmann::json lines = {{"attributes", {{"POSITION", p}}}, {"mode", 1}};
    w.json["meshes"][0]["primitives"].push_back(lines);
    w.json["meshes"][0]["primitives"].push_back(lines);
    w.json["extensionsUsed"] = {"KHR_texture_transform", "EXT_made_up", "KHR_lights_punctual"};
    w.json["images"] = {{{"uri", "data:image/png;base64,AAAA"}}};
    w.json["textures"] = {{{"source", 0}}};
    w.json["materials"] = {
        {{"name", "painted"},
         {"occlusionTexture", {{"index", 0}}},
         {"extensions", {{"KHR_materials_sheen", {{"sheenColorTexture", {{"index", 0}}}}}}}},
        {{"name", "glass"}, {"alphaMode", "BLEND"}}};
    w.json["meshes"][0]["primitives"][0]["material"] = 0;
    int t = w.accessor(w.view(std::vector<float>{0, 1}), GltfWriter::kFloat, 2, "SCALAR");
    int o = w.accessor(w.view(std::vector<float>{0, 0, 0, 1, 1, 1}), GltfWriter::kFloat, 2, "VEC3");
    w.json["animations"] = {
        {{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}},
         {"samplers", {{{"input", t}, {"output", o}}}}}};
    glint::SceneDescription s = load(write(w));
    std::string file = dir_ + "/model.gltf";
    std::vector<std::string> expected = {
        file + ": warning: 1 animation(s) not played: rendering the rest pose",
        file + ": warning: extensions not supported, ignored: EXT_made_up",
        file +
            ": warning: textures not applied: 'painted' (occlusionTexture, "
            "KHR_materials_sheen.sheenColorTexture)",
        file + ": warning: primitives of mode LINES skipped: only TRIANGLES are rendered"};
    EXPECT_EQ(s.warnings, expected);
    EXPECT_EQ(s.shapes.size(), 1u);
}

TEST_F(Gltf, LightsPunctualLampHasItsLightsAndNoEnvironment) {
    SHARED_MODEL(path, "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf");
    glint::SceneDescription s = load(path);
    // Its five point lights, and an area light per placement of an emissive material.
    size_t emissive = 0;
    for (const glint::ShapeRecord& r : s.shapes)
        for (const glint::ShapePlacement& p : r.placements) emissive += p.material->isEmissive();
    EXPECT_EQ(s.lights.size(), 5u + emissive);
    for (const auto& l : s.lights) EXPECT_FALSE(l->isInfinite());
}

// The command line renders a .glb out of the box (scenes/gltf/Box is Cesium's CC-BY 4.0 Box).
TEST_F(Gltf, CommandLineRendersABinaryModel) {
    std::string out = dir_ + "/box.png";
    auto r =
        glint::test::runGlint("render " + std::string(GLINT_SOURCE_DIR) +
                              "/scenes/gltf/Box/Box.glb -o " + out + " --resolution 32x32 --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_GT(fs::file_size(out), 0u);
    EXPECT_EQ(r.output, "");
}

}  // namespace
