// SPDX-License-Identifier: Apache-2.0
// Building the Embree scene from the scene records: native triangles (baked into render space,
// or instanced when a mesh is placed more than once), Embree's sphere points, user geometry for
// analytic shapes, and the list of unbounded shapes kept out of the BVH. Its own file because
// the records it reads are being reworked (explicit mesh assets and placements), and because
// checking what plugins hand over (mesh indices, bounds Embree can hold) belongs with it.
#pragma once

#include "accel/geometry_record.h"
#include "accel/subdivision_choice.h"

#include "scene/scene.h"

#include <embree3/rtcore.h>

#include <memory>
#include <vector>

namespace glint::accel {

/// The Embree scene and everything its callbacks and queries read. Owns the Embree handles.
struct BuiltScene {
    RTCScene scene = nullptr;
    /// One per shared mesh, placed by the instances in `scene`.
    std::vector<RTCScene> childScenes;
    /// By top-level geometry ID; the unbounded shapes' records follow the Embree geometries'.
    RecordTable records;
    /// Records of the meshes inside child scenes (not indexed by top-level IDs).
    RecordTable meshRecords;
    /// Indices in `records` of the shapes without finite bounds (infinite planes), which are
    /// outside the BVH and tested on every ray.
    std::vector<unsigned> unbounded;
    /// Shading normals mapped into render space with baked meshes.
    std::vector<std::unique_ptr<Vec3f[]>> ownedNormals;
    /// Tangents mapped into render space with baked meshes.
    std::vector<std::unique_ptr<VertexTangent[]>> ownedTangents;
    /// Meshes built once and instanced, and the Embree instances placing them.
    int sharedMeshes = 0, instances = 0;
    /// The way and rates "auto" took for each subdiv shape that asked for them, in scene order.
    std::vector<SubdivisionChoice> subdivisionChoices;

    BuiltScene() = default;
    ~BuiltScene();
    BuiltScene(const BuiltScene&) = delete;
    BuiltScene& operator=(const BuiltScene&) = delete;
};

/// Builds and commits the scene; `robust` sets RTC_SCENE_FLAG_ROBUST. Throws glint::Error (at
/// the shape's file:line) when a shape's geometry is invalid or Embree rejects it.
std::unique_ptr<BuiltScene> buildScene(const SceneDescription& desc, bool robust);

}  // namespace glint::accel
