// SPDX-License-Identifier: Apache-2.0
// Vertex tangents: MikkTSpace's, generated for glTF primitives with a normal map and no TANGENT
// (scene/gltf_tangents.h), against analytic ones; TANGENT given in a file reaching
// SurfaceHit::tangent through placements that mirror; bad TANGENT accessors and mesh tangents as
// errors; and the pbr material's normal map in the tangent frame.
#include "scene/gltf_tangents.h"
#include "gltf_writer.h"
#include "temp_dir.h"
#include "test_support.h"

#include <glint/material.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using glint::Vec3d;
using glint::Vec3f;
using glint::gltf::GeneratedTangents;
using glint::gltf::generateTangents;
using glint::test::GltfWriter;

// The generator works in double on inputs of magnitude about 1: a tangent is a few dozen
// roundings of 2^-53 from its exact value (its sums are of unit vectors weighted by angles, all
// well conditioned here), far inside this.
constexpr double kDoubleTolerance = 64 * DBL_EPSILON;

// A cylinder of radius 1 and height 1 about +z: `sides` facets, a column of two vertices at
// each angle theta_j = 2 pi j / sides (j = 0 .. sides: the seam's columns are separate vertices
// with u = 0 and u = 1), bottom then top, normals radial. Its uvs are u = j / sides and
// v = z + shear_j, shear_j = kShear on odd columns and 0 on even ones: each facet's dp/du
// tilts up or down by turns, so a vertex's tangent is horizontal only if its neighbouring
// facets are averaged by their corner angles (equal on both sides by symmetry).
constexpr int kSides = 12;
constexpr double kShear = 0.3;

struct Cylinder {
    std::vector<double> positions, normals, uvs, indices;
};

double shear(int column) {
    return column % 2 ? kShear : 0;
}

Cylinder cylinder() {
    Cylinder c;
    for (int j = 0; j <= kSides; ++j)
        for (int z = 0; z <= 1; ++z) {
            double theta = 2 * glint::kPiD * j / kSides;
            c.positions.insert(c.positions.end(), {std::cos(theta), std::sin(theta), double(z)});
            c.normals.insert(c.normals.end(), {std::cos(theta), std::sin(theta), 0});
            c.uvs.insert(c.uvs.end(), {double(j) / kSides, z + shear(j)});
        }
    for (int j = 0; j < kSides; ++j) {
        // Counter-clockwise seen from outside; vertex 2j is the bottom of column j, 2j+1 its top.
        double b0 = 2 * j, t0 = 2 * j + 1, b1 = 2 * j + 2, t1 = 2 * j + 3;
        c.indices.insert(c.indices.end(), {b0, b1, t1, b0, t1, t0});
    }
    return c;
}

// The same triangles with three vertices of their own each, as an unindexed glTF mesh has them.
Cylinder unindexed(const Cylinder& c) {
    Cylinder u;
    for (double i : c.indices) {
        auto v = size_t(i);
        u.positions.insert(u.positions.end(), c.positions.begin() + long(3 * v),
                           c.positions.begin() + long(3 * v + 3));
        u.normals.insert(u.normals.end(), c.normals.begin() + long(3 * v),
                         c.normals.begin() + long(3 * v + 3));
        u.uvs.insert(u.uvs.end(), c.uvs.begin() + long(2 * v), c.uvs.begin() + long(2 * v + 2));
        u.indices.push_back(double(u.indices.size()));
    }
    return u;
}

Vec3d tangentOf(const GeneratedTangents& g, size_t v) {
    return {g.tangents[4 * v], g.tangents[4 * v + 1], g.tangents[4 * v + 2]};
}

// The analytic tangent of column j: d/du along the facets' mean, horizontal (-sin, cos, 0); at
// the seam, where one facet meets the vertex, that facet's dp/du in the vertex's tangent plane:
// (sin(dtheta) (-sin, cos, 0) - dshear z) / du, dshear the jump of v across the facet.
Vec3d analyticTangent(int j) {
    const double dTheta = 2 * glint::kPiD / kSides, theta = dTheta * j;
    const Vec3d horizontal{-std::sin(theta), std::cos(theta), 0};
    if (j != 0 && j != kSides) return horizontal;
    double jump = j == 0 ? shear(1) - shear(0) : shear(kSides) - shear(kSides - 1);
    return glint::normalize(horizontal * std::sin(dTheta) - Vec3d{0, 0, jump});
}

double angleBetween(const Vec3d& a, const Vec3d& b) {
    return std::atan2(glint::length(glint::cross(a, b)), glint::dot(a, b));
}

TEST(GeneratedTangents, CylinderTangentsAreTheAnalyticOnes) {
    Cylinder c = cylinder();
    GeneratedTangents g = generateTangents(c.positions, c.normals, c.uvs, c.indices);
    EXPECT_TRUE(g.copies.empty());  // one orientation everywhere: no vertex is split
    EXPECT_EQ(g.indices, c.indices);
    for (int j = 0; j <= kSides; ++j)
        for (int z = 0; z <= 1; ++z) {
            auto v = size_t(2 * j + z);
            EXPECT_LT(angleBetween(tangentOf(g, v), analyticTangent(j)), kDoubleTolerance)
                << "column " << j << " z " << z;
            EXPECT_NEAR(glint::length(tangentOf(g, v)), 1, kDoubleTolerance);
            // u along +theta, v along +z, normal outward: a right-handed frame.
            EXPECT_EQ(g.tangents[4 * v + 3], 1);
        }
}

TEST(GeneratedTangents, UnindexedCornersAreWeldedFirst) {
    Cylinder c = cylinder(), u = unindexed(c);
    GeneratedTangents indexed = generateTangents(c.positions, c.normals, c.uvs, c.indices);
    GeneratedTangents corners = generateTangents(u.positions, u.normals, u.uvs, u.indices);
    ASSERT_EQ(corners.tangents.size(), 4 * c.indices.size());
    for (size_t k = 0; k < c.indices.size(); ++k) {
        auto v = size_t(c.indices[k]);
        EXPECT_LT(angleBetween(tangentOf(corners, k), tangentOf(indexed, v)), kDoubleTolerance)
            << "corner " << k;
        EXPECT_EQ(corners.tangents[4 * k + 3], indexed.tangents[4 * v + 3]);
    }
}

// The unit square in z = 0 facing +z, as two triangles (0, 1, 2), (0, 2, 3) over corners
// (0,0), (1,0), (1,1), (0,1), with uvs `uvs`.
GeneratedTangents square(const std::vector<double>& uvs) {
    return generateTangents({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0},
                            {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, uvs, {0, 1, 2, 0, 2, 3});
}

TEST(GeneratedTangents, MirroredUvsHaveSignMinusOne) {
    GeneratedTangents plain = square({0, 0, 1, 0, 1, 1, 0, 1});
    GeneratedTangents mirrored = square({1, 0, 0, 0, 0, 1, 1, 1});  // u = 1 - x
    for (size_t v = 0; v < 4; ++v) {
        EXPECT_EQ(tangentOf(plain, v), Vec3d(1, 0, 0));
        EXPECT_EQ(plain.tangents[4 * v + 3], 1);
        EXPECT_EQ(tangentOf(mirrored, v), Vec3d(-1, 0, 0));  // still along +u
        EXPECT_EQ(mirrored.tangents[4 * v + 3], -1);
    }
}

// Two unit squares side by side sharing the column x = 1, uvs mirrored about it (u = x on the
// left, 2 - x on the right), the column's vertices shared: MikkTSpace gives their corners one
// frame on each side, so each is split in two.
TEST(GeneratedTangents, VerticesWhereMirroredHalvesMeetAreSplit) {
    // 0 (0,0) 1 (1,0) 2 (2,0) 3 (0,1) 4 (1,1) 5 (2,1)
    std::vector<double> positions = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0};
    std::vector<double> normals;
    for (int v = 0; v < 6; ++v) normals.insert(normals.end(), {0, 0, 1});
    std::vector<double> uvs = {0, 0, 1, 0, 0, 0, 0, 1, 1, 1, 0, 1};
    std::vector<double> indices = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
    GeneratedTangents g = generateTangents(positions, normals, uvs, indices);
    EXPECT_EQ(g.copies, (std::vector<size_t>{1, 4}));
    ASSERT_EQ(g.tangents.size(), 4u * 8);
    for (size_t k = 0; k < indices.size(); ++k) {
        auto v = size_t(g.indices[k]);
        const bool left = k < 6;
        EXPECT_EQ(tangentOf(g, v), Vec3d(left ? 1 : -1, 0, 0)) << "corner " << k;
        EXPECT_EQ(g.tangents[4 * v + 3], left ? 1 : -1) << "corner " << k;
        // A split corner still names a copy of its own vertex.
        size_t original = v < 6 ? v : g.copies[v - 6];
        EXPECT_EQ(original, size_t(indices[k])) << "corner " << k;
    }
}

// A triangle without uv area joins its neighbour's group and adds nothing to it; a vertex only
// it reaches keeps MikkTSpace's default, (1, 0, 0) with sign -1.
TEST(GeneratedTangents, DegenerateUvTrianglesFallBackAsMikkTSpace) {
    // The second triangle's uvs lie on one line.
    GeneratedTangents g = square({0, 0, 0, 1, 1, 1, 2, 2});
    // Triangle (0, 1, 2) maps (x, y) to uv (y, x): dp/du = (0, 1, 0), a mirrored frame (its uv
    // area is negative). Triangle (0, 2, 3) shares vertices 0 and 2 and takes that frame there.
    for (size_t v : {0, 1, 2}) {
        EXPECT_EQ(tangentOf(g, v), Vec3d(0, 1, 0)) << v;
        EXPECT_EQ(g.tangents[4 * v + 3], -1) << v;
    }
    EXPECT_EQ(tangentOf(g, 3), Vec3d(1, 0, 0));
    EXPECT_EQ(g.tangents[4 * 3 + 3], -1);
}

// ---- Through the importer ------------------------------------------------------------------

glint::SceneDescription load(const std::string& path) {
    glint::SceneOverrides o;
    o.renderSpace = glint::RenderSpace::World;
    return glint::loadScene(path, glint::test::host(), o);
}

template <typename T>
std::vector<float> floats(const std::vector<T>& v) {
    return {v.begin(), v.end()};
}

// The triangle (0,0,0), (1,0,0), (0,1,0) facing +z with TANGENT accessor `tangent`, placed as is
// and mirrored by a node scaled (-1, 1, 1) and moved to x = 5: a shared mesh, so the second hit
// is mapped through an Embree instance.
GltfWriter tangentTriangle(int tangentAccessorOf(GltfWriter&), bool withNormals = true) {
    GltfWriter w;
    int p = w.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    int i = w.indices({0, 1, 2});
    nlohmann::json attributes = {{"POSITION", p}, {"TANGENT", tangentAccessorOf(w)}};
    if (withNormals)
        attributes["NORMAL"] =
            w.data(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, GltfWriter::kFloat, "VEC3", 3);
    int m = w.mesh(p, i, {{"attributes", attributes}});
    w.node({{"mesh", m}});
    w.node({{"mesh", m}, {"translation", {5, 0, 0}}, {"scale", {-1, 1, 1}}});
    w.scene({0, 1});
    return w;
}

// Vertex tangents (1, 0, 0), (0, 1, 0), (0.6, 0, 0.8), signs 1, 1, -1 (w = -0.5 read by its
// sign).
int goodTangents(GltfWriter& w) {
    return w.data(std::vector<float>{1, 0, 0, 1, 0, 1, 0, 1, 0.6f, 0, 0.8f, -0.5f},
                  GltfWriter::kFloat, "VEC4", 4);
}

class GltfTangents : public ::testing::Test {
  protected:
    std::string write(GltfWriter& w) {
        std::string path = dir_ + "/model.gltf";
        w.writeGltf(path);
        return path;
    }
    glint::test::TempDirWithOwnCache temp_;
    std::string dir_ = temp_.path();
};

TEST_F(GltfTangents, GivenTangentsReachTheHitInRenderSpace) {
    GltfWriter w = tangentTriangle(goodTangents);
    glint::SceneDescription s = load(write(w));
    glint::EmbreeScene accel(s);
    ASSERT_EQ(accel.instances(), 2);
    // At (x, y) the barycentrics are (1 - x - y, x, y).
    const float x = 0.25f, y = 0.125f, b0 = 1 - x - y;
    const Vec3f object = Vec3f{1, 0, 0} * b0 + Vec3f{0, 1, 0} * x + Vec3f{0.6f, 0, 0.8f} * y;
    // Embree's barycentrics are within a few float roundings of (x, y), and the tangents
    // differ by at most sqrt(2) between vertices.
    constexpr float kBarycentricTolerance = 8 * FLT_EPSILON;
    // The signs interpolate to b0 + x - y > 0.
    for (bool mirrored : {false, true}) {
        glint::SurfaceHit hit;
        glint::Ray ray{{mirrored ? 5 - x : x, y, 5}, {0, 0, -1}};
        ASSERT_TRUE(accel.intersect(ray, std::numeric_limits<float>::infinity(), &hit));
        Vec3f expected = mirrored ? Vec3f{-object.x, object.y, object.z} : object;
        EXPECT_NEAR(hit.tangent.x, expected.x, kBarycentricTolerance) << mirrored;
        EXPECT_NEAR(hit.tangent.y, expected.y, kBarycentricTolerance) << mirrored;
        EXPECT_NEAR(hit.tangent.z, expected.z, kBarycentricTolerance) << mirrored;
        // A mirror turns the frame's handedness.
        EXPECT_EQ(hit.tangentSign, mirrored ? -1 : 1);
    }
    // Where the third vertex's sign dominates: b0 + x - y < 0.
    glint::SurfaceHit hit;
    ASSERT_TRUE(accel.intersect({{0.05f, 0.9f, 5}, {0, 0, -1}},
                                std::numeric_limits<float>::infinity(), &hit));
    EXPECT_EQ(hit.tangentSign, -1);
}

TEST_F(GltfTangents, WithoutNormalsTangentsAreIgnored) {
    GltfWriter w = tangentTriangle(goodTangents, false);
    glint::SceneDescription s = load(write(w));
    glint::EmbreeScene accel(s);
    glint::SurfaceHit hit;
    ASSERT_TRUE(accel.intersect({{0.25f, 0.25f, 5}, {0, 0, -1}},
                                std::numeric_limits<float>::infinity(), &hit));
    EXPECT_EQ(hit.tangentSign, 0);
    EXPECT_EQ(hit.tangent, Vec3f(0, 0, 0));
}

// Renders the file and returns the single error line.
std::string errorOf(const std::string& path) {
    glint::test::CommandResult r =
        glint::test::runGlint("render " + path + " --quiet -o " + path + ".png");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(path + ".png"));
    return r.output;
}

TEST_F(GltfTangents, BadTangentAccessorsAreErrorsAtTheirPointers) {
    auto vec3 = [](GltfWriter& w) {
        return w.data(std::vector<float>{1, 0, 0, 0, 1, 0, 1, 0, 0}, GltfWriter::kFloat, "VEC3", 3);
    };
    auto two = [](GltfWriter& w) {
        return w.data(std::vector<float>{1, 0, 0, 1, 0, 1, 0, 1}, GltfWriter::kFloat, "VEC4", 4);
    };
    auto nan = [](GltfWriter& w) {
        float n = std::numeric_limits<float>::quiet_NaN();
        return w.data(std::vector<float>{1, 0, 0, 1, 0, n, 0, 1, 1, 0, 0, 1}, GltfWriter::kFloat,
                      "VEC4", 4);
    };
    struct Case {
        int (*accessor)(GltfWriter&);
        std::string message;
    };
    // The TANGENT accessor is the third (after POSITION and the indices).
    for (const Case& c :
         {Case{vec3,
               "is VEC3, but /meshes/0/primitives/0/attributes/TANGENT needs VEC4 at "
               "/accessors/2/type"},
          Case{two, "has 2 elements, POSITION has 3 at /meshes/0/primitives/0/attributes/TANGENT"},
          Case{nan,
               "element 1 (read by /meshes/0/primitives/0/attributes/TANGENT) is not finite "
               "(nan) at /accessors/2"}}) {
        GltfWriter w = tangentTriangle(c.accessor);
        std::string path = write(w);
        std::string e = errorOf(path);
        EXPECT_NE(e.find(path + ": error: " + c.message + "\n"), std::string::npos) << e;
    }
}

TEST(MeshShape, TangentsAreFourFiniteNumbersPerVertexWithASign) {
    auto meshWith = [](const std::string& tangents) {
        return glint::test::errorOf([&] {
            glint::test::loadScene(R"({"camera": {"type": "perspective"}, "shapes": [{"type":
                "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2],
                "tangents": )" + tangents +
                                   "}]}");
        });
    };
    std::string e = meshWith("[1, 0, 0, 1, 1, 0, 0, 1]");
    EXPECT_NE(e.find("tangents"), std::string::npos) << e;
    EXPECT_NE(e.find("four numbers (x, y, z, sign) per vertex (12), got 8"), std::string::npos)
        << e;
    e = meshWith("[1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 0.5]");
    EXPECT_NE(e.find("the sign of vertex 2 (entry 11) must be -1 or 1"), std::string::npos) << e;
    EXPECT_NE(e.find(":3:"), std::string::npos) << e;  // the key's line
}

// ---- The normal map in the tangent frame ---------------------------------------------------

// A 1x1 PNG of `rgb`, a normal map's raw data.
void writePng(const std::string& path, const unsigned char (&rgb)[3]) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(1, 1, 3, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb));
    out->close();
}

// The sheared cylinder as a glTF mesh (float accessors, glTF's v = 1 - Glint's) whose pbr
// material has the normal map normal.png at `scale`, without TANGENT.
GltfWriter normalMappedCylinder(double scale) {
    Cylinder c = cylinder();
    GltfWriter w;
    std::vector<float> uvs = floats(c.uvs);
    for (size_t i = 1; i < uvs.size(); i += 2) uvs[i] = 1 - uvs[i];
    int p = w.positions(floats(c.positions));
    int n = w.data(floats(c.normals), GltfWriter::kFloat, "VEC3", 3);
    int t = w.data(uvs, GltfWriter::kFloat, "VEC2", 2);
    std::vector<uint32_t> indices(c.indices.begin(), c.indices.end());
    int i = w.indices(indices);
    w.json["images"] = {{{"uri", "normal.png"}}};
    w.json["textures"] = {{{"source", 0}}};
    w.json["materials"] = {{{"normalTexture", {{"index", 0}, {"scale", scale}}}}};
    w.node({{"mesh", w.mesh(p, i,
                            {{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t}}},
                             {"material", 0}})}});
    w.scene({0});
    return w;
}

// The mapped normal (2 rgb - 1) (scale, scale, 1) in the frame of `tangent` (made orthogonal to
// unit `n`) and cross(n, tangent) * sign.
Vec3d inFrame(const Vec3d& n, const Vec3d& tangent, double sign, const unsigned char (&rgb)[3],
              double scale) {
    Vec3d t = glint::normalize(tangent - n * glint::dot(n, tangent));
    Vec3d b = glint::cross(n, t) * sign;
    Vec3d local{(2 * rgb[0] / 255.0 - 1) * scale, (2 * rgb[1] / 255.0 - 1) * scale,
                2 * rgb[2] / 255.0 - 1};
    return glint::normalize(t * local.x + b * local.y + n * local.z);
}

TEST_F(GltfTangents, NormalMapsUseTheGeneratedTangents) {
    const unsigned char rgb[3] = {220, 60, 200};
    const double scale = 0.8;
    writePng(dir_ + "/normal.png", rgb);
    GltfWriter w = normalMappedCylinder(scale);
    glint::SceneDescription s = load(write(w));
    ASSERT_EQ(s.shapes.size(), 1u);
    const glint::TriangleMesh& mesh = *s.shapes[0].shape->nativeGeometry().mesh;
    ASSERT_EQ(mesh.tangents.size(), mesh.positions.size());
    glint::EmbreeScene accel(s);
    // Near the bottom of column 1 (theta = 30 degrees), on the facet between columns 1 and 2,
    // whose dp/du tilts down by the shear: the vertex tangents are horizontal there.
    const double theta = 2 * glint::kPiD / kSides * 1.1;
    glint::SurfaceHit hit;
    glint::Ray ray{{float(3 * std::cos(theta)), float(3 * std::sin(theta)), 0.05f},
                   {float(-std::cos(theta)), float(-std::sin(theta)), 0}};
    ASSERT_TRUE(accel.intersect(ray, std::numeric_limits<float>::infinity(), &hit));
    ASSERT_NE(hit.material, nullptr);
    ASSERT_EQ(hit.tangentSign, 1);
    // The hit's barycentrics, from its point on the triangle.
    const uint32_t* tri = mesh.indices.data() + 3 * size_t(hit.primitiveId);
    Vec3d p0(mesh.positions[tri[0]]), p1(mesh.positions[tri[1]]), p2(mesh.positions[tri[2]]);
    Vec3d e1 = p1 - p0, e2 = p2 - p0, q = Vec3d(hit.p) - p0;
    double d11 = glint::dot(e1, e1), d12 = glint::dot(e1, e2), d22 = glint::dot(e2, e2);
    double q1 = glint::dot(q, e1), q2 = glint::dot(q, e2), det = d11 * d22 - d12 * d12;
    double b1 = (d22 * q1 - d12 * q2) / det, b2 = (d11 * q2 - d12 * q1) / det, b0 = 1 - b1 - b2;
    Vec3d tangent = Vec3d(mesh.tangents[tri[0]].direction) * b0 +
                    Vec3d(mesh.tangents[tri[1]].direction) * b1 +
                    Vec3d(mesh.tangents[tri[2]].direction) * b2;
    const Vec3d n(hit.ns);
    Vec3d expected = inFrame(n, tangent, 1, rgb, scale);
    // Today's frame before tangents, dp/du: a different normal by far.
    Vec3d perFacet = inFrame(n, Vec3d(hit.dpdu), 1, rgb, scale);
    // Both are a few dozen float roundings (2^-24) of unit vectors from the mesh's data.
    constexpr double kFloatTolerance = 64 * FLT_EPSILON;
    EXPECT_GT(angleBetween(expected, perFacet), 100 * kFloatTolerance);
    hit.material->perturbShading(&hit);
    EXPECT_LT(angleBetween(Vec3d(hit.ns), expected), kFloatTolerance)
        << hit.ns.x << " " << hit.ns.y << " " << hit.ns.z;
}

TEST_F(GltfTangents, NoNormalMapNoTangents) {
    Cylinder c = cylinder();
    GltfWriter w;
    int p = w.positions(floats(c.positions));
    int n = w.data(floats(c.normals), GltfWriter::kFloat, "VEC3", 3);
    int t = w.data(floats(c.uvs), GltfWriter::kFloat, "VEC2", 2);
    std::vector<uint32_t> indices(c.indices.begin(), c.indices.end());
    w.json["materials"] = {{{"pbrMetallicRoughness", {{"roughnessFactor", 0.5}}}}};
    w.node({{"mesh", w.mesh(p, w.indices(indices),
                            {{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t}}},
                             {"material", 0}})}});
    w.scene({0});
    glint::SceneDescription s = load(write(w));
    EXPECT_TRUE(s.shapes[0].shape->nativeGeometry().mesh->tangents.empty());
}

// ---- Against the tangents of the shared sample models ---------------------------------------

const std::string kShared = std::string(GLINT_SOURCE_DIR) + "/../shared/gltf/";

struct Agreement {
    double meanAngle = 0;  // radians, over the corners
    double sameSign = 0;   // fraction of corners
};

// The generated tangents of the model's first mesh against the TANGENT it carries, corner by
// corner.
Agreement agreementOf(const std::string& model) {
    glint::SceneDescription s = load(kShared + model);
    const glint::TriangleMesh& mesh = *s.shapes.at(0).shape->nativeGeometry().mesh;
    std::vector<double> positions, normals, uvs, indices(mesh.indices.begin(), mesh.indices.end());
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        positions.insert(positions.end(),
                         {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z});
        normals.insert(normals.end(), {mesh.normals[v].x, mesh.normals[v].y, mesh.normals[v].z});
        uvs.insert(uvs.end(), {mesh.uvs[v].x, mesh.uvs[v].y});
    }
    GeneratedTangents g = generateTangents(positions, normals, uvs, indices);
    Agreement a;
    size_t same = 0;
    for (size_t k = 0; k < indices.size(); ++k) {
        const glint::VertexTangent& given = mesh.tangents[size_t(indices[k])];
        auto v = size_t(g.indices[k]);
        if (g.tangents[4 * v + 3] == given.sign) ++same;
        a.meanAngle += angleBetween(tangentOf(g, v), Vec3d(given.direction));
    }
    a.meanAngle /= double(indices.size());
    a.sameSign = double(same) / double(indices.size());
    return a;
}

// Avocado's TANGENT comes from Unity's exporter, whose tangents are MikkTSpace's (in float):
// measured, 0.9985 of the corners have the generated sign and the mean angle is 0.467 degrees,
// the rest where Unity split or merged vertices otherwise. The bounds, twice those misses, guard
// the figures. Suzanne's (the VKTS exporter's, w = 1 on every vertex) are not MikkTSpace's: its
// figures are printed, not asserted.
TEST(GeneratedTangents, AgreeWithAvocadosMikkTSpaceTangents) {
    for (const char* model : {"Avocado/glTF/Avocado.gltf", "Suzanne/glTF/Suzanne.gltf"}) {
        if (!fs::exists(kShared + model)) GTEST_SKIP() << "needs " << kShared << model;
        Agreement a = agreementOf(model);
        std::printf("%s: generated vs TANGENT: %.4f of corners same sign, mean angle %.3g deg\n",
                    model, a.sameSign, a.meanAngle * 180 / glint::kPiD);
        if (std::string(model).starts_with("Avocado")) {
            EXPECT_GT(a.sameSign, 1 - 2 * (1 - 0.9985));
            EXPECT_LT(a.meanAngle * 180 / glint::kPiD, 2 * 0.467);
        }
    }
}

}  // namespace
