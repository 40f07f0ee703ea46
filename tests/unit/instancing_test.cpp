// SPDX-License-Identifier: Apache-2.0
// A mesh placed more than once is built once and instanced, each placement keeping its own
// transform and material.
#include "test_support.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using glint::Colour;
using glint::test::pixel;

TEST(Instancing, ShapesNamingTheSameFileShareOneMesh) {
    std::string dir = glint::test::makeTempDir();
    // A unit quad in z = 0 facing +z.
    glint::test::writeFile(dir + "/quad.obj",
                           "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
    auto scene = glint::test::loadScene(R"({
      "render": {"resolution": [2, 1]},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 1},
      "materials": [
        {"name": "red", "type": "classic", "pigment": [1, 0, 0], "ambient": 1, "diffuse": 0},
        {"name": "glass", "type": "classic", "pigment": [0, 0, 1], "ambient": 1, "diffuse": 0,
         "transmission": 0.5}],
      "shapes": [
        {"type": "mesh", "file": "quad.obj", "material": "red",
         "transform": [{"scale": 0.5}, {"translate": [-0.5, 0, 0]}]},
        {"type": "mesh", "file": "quad.obj", "material": "glass",
         "transform": [{"scale": 0.5}, {"translate": [0.5, 0, 0]}]}
      ]})",
                                        dir);
    glint::EmbreeScene accel(scene);
    EXPECT_EQ(accel.sharedMeshes(), 1);
    EXPECT_EQ(accel.instances(), 2);
    EXPECT_EQ(scene.shapes[0].shape->nativeGeometry().mesh,
              scene.shapes[1].shape->nativeGeometry().mesh);

    glint::RenderResult r = glint::test::render(scene);
    EXPECT_EQ(pixel(r.image, 0, 0), Colour(1, 0, 0));  // left placement: its own material
    EXPECT_EQ(pixel(r.image, 1, 0).b, 1.f);            // right one: blue plus what it shows through
    // Shadow rays: the opaque placement blocks, the transmissive one lets half through.
    EXPECT_EQ(accel.transmittance({{-0.5f, 0, 1}, {0, 0, -1}}, 2), Colour(0.f));
    EXPECT_EQ(accel.transmittance({{0.5f, 0, 1}, {0, 0, -1}}, 2), Colour(0.5f));
    std::filesystem::remove_all(dir);
}

TEST(Instancing, AMeshPlacedOnceIsNotInstanced) {
    auto scene = glint::test::loadScene(R"({"camera": {"type": "perspective"}, "shapes": [
        {"type": "mesh", "positions": [[0,0,0],[1,0,0],[0,1,0]], "indices": [0, 1, 2]},
        {"type": "mesh", "positions": [[0,0,0],[1,0,0],[0,1,0]], "indices": [0, 1, 2],
         "instances": [[{"translate": [0, 0, -1]}], [{"translate": [0, 0, -2]}], [{"translate": [0, 0, -3]}]]}]})");
    glint::EmbreeScene accel(scene);
    EXPECT_EQ(accel.sharedMeshes(), 1);
    EXPECT_EQ(accel.instances(), 3);
}

}  // namespace
