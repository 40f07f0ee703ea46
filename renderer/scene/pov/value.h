// SPDX-License-Identifier: Apache-2.0
// What a POV-Ray scene's identifiers can hold: numbers, vectors, colours and strings, and the
// scene items #declare names (objects, textures, finishes, ...). Scene items are kept in
// POV-Ray's own terms, in its left-handed world, until scene/pov/emit.cpp turns them into Glint
// objects; heavy parts are shared, so that declaring or reusing an object copies pointers.
#pragma once

#include "scene/param_set.h"
#include "scene/pov/lexer.h"

#include <glint/math.h>

#include <array>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint::pov {

/// `v` truncated toward zero as a cast would, but defined for every double: NaN is 0 and a
/// value past I's range is its nearest bound (a scene's numbers are not to be trusted).
template <typename I>
I truncateTo(double v) {
    if (!(v == v)) return 0;
    if (v <= double(std::numeric_limits<I>::min())) return std::numeric_limits<I>::min();
    if (v >= double(std::numeric_limits<I>::max())) return std::numeric_limits<I>::max();
    return I(v);
}

/// A colour with POV-Ray's filter and transmit channels.
struct Colour5 {
    double r = 0, g = 0, b = 0, filter = 0, transmit = 0;
};

/// One entry of a color_map.
struct MapEntry {
    double value = 0;
    Colour5 colour;
};

/// A pigment: a colour, or a pattern given to Glint's pattern texture.
struct Pigment {
    Colour5 colour;
    /// The pattern texture's description, without its placement; empty for a plain colour.
    std::shared_ptr<const ObjectDesc> pattern;
    /// Maps the pigment's space to the world: the pigment's own transformations, then those of
    /// the objects it was applied to.
    Transform worldFromPigment;
    /// uv_mapping: the pattern is looked up at the surface's (u, v, 0), placed by the pigment's
    /// own transformations alone (`uvFromPigment`; POV-Ray moves no uv-mapped pattern with its
    /// object).
    bool uvMapping = false;
    Transform uvFromPigment;
    FileLoc loc;
};

/// POV-Ray 3.7's classic finish with its defaults (../shared/notes/povray-conventions.md).
struct Finish {
    std::array<double, 3> ambient = {0.1, 0.1, 0.1};
    std::array<double, 3> emission = {0, 0, 0};
    double diffuse = 0.6, brilliance = 1;
    double phong = 0, phongSize = 40, specular = 0, roughness = 0.05;
    std::array<double, 3> reflectionMin = {0, 0, 0}, reflectionMax = {0, 0, 0};
    bool reflectionFresnel = false, conserveEnergy = false;
    double reflectionFalloff = 1, reflectionExponent = 1, reflectionMetallic = 0;
    double metallic = 0;
};

struct Interior {
    double ior = 1, fadeDistance = 0, fadePower = 0;
    std::array<double, 3> fadeColour = {0, 0, 0};
};

/// A normal { }: the pattern texture's description (its `normal` set), without its placement
/// and amount, which are kept apart so that a declared normal can be re-opened.
struct Normal {
    std::shared_ptr<const ObjectDesc> pattern;
    /// The amount after the pattern keyword, or bump_size; and accuracy (POV-Ray's defaults).
    double bumpSize = 0.5, accuracy = 0.02;
    /// Maps the normal's space to the world, as Pigment::worldFromPigment does.
    Transform worldFromNormal;
    FileLoc loc;
};

struct TextureMap;

/// A texture: plain (a pigment, a finish and a normal), possibly over more plain layers (POV-Ray's
/// layered textures), or patterned (`map`: a texture_map, or a pattern with a texture list),
/// which POV-Ray neither layers over nor under anything.
struct Texture {
    /// The top layer; a patterned texture's are unused, but its pigment's placement moves with
    /// it, so that emit.cpp finds where its textures sit (worldFromPigment) as for any other.
    Pigment pigment;
    Finish finish;
    /// Empty without a normal, or for a normal of a kind Glint does not have (a warning).
    std::optional<Normal> normal;
    /// The layers beneath the top one, top first (POV-Ray puts the last texture written on top).
    /// Each is plain and has no layers of its own.
    std::vector<Texture> below;
    /// A patterned texture's pattern and entries; null for a plain one.
    std::shared_ptr<const TextureMap> map;

    /// Applies a transformation given after the texture's pigment and normal (the texture's
    /// own, or its object's), to every layer and every texture of its map.
    void transform(const Transform& t);
};

/// A patterned texture. POV-Ray evaluates the entries at the point its pattern's transformations
/// took, so a transformation of the whole moves the entries with the pattern; here each keeps its
/// own placement and every transformation is applied to all (Texture::transform).
struct TextureMap {
    /// The pattern texture's description (`pattern` with its arguments and modifiers), without
    /// its placement or colours.
    ObjectDesc pattern;
    /// Maps the pattern's space to the world, as Pigment::worldFromPigment does.
    Transform worldFromPattern;
    /// checker, hexagon, brick: one texture per block, entry i for the block of value i.
    bool block = false;
    struct Entry {
        double value = 0;
        Texture texture;
    };
    /// Values ascending, as a texture_map's (a block pattern's are 0, 1, 2).
    std::vector<Entry> entries;
    FileLoc loc;
};

inline void Texture::transform(const Transform& t) {
    pigment.worldFromPigment = t * pigment.worldFromPigment;
    if (normal) normal->worldFromNormal = t * normal->worldFromNormal;
    for (Texture& layer : below) layer.transform(t);
    if (map) {
        auto moved = std::make_shared<TextureMap>(*map);
        moved->worldFromPattern = t * moved->worldFromPattern;
        for (TextureMap::Entry& e : moved->entries) e.texture.transform(t);
        map = std::move(moved);
    }
}

struct Object;

/// A light_source, in the world of the object that holds it.
struct Light {
    Vec3d location, pointAt{0, 0, 0};
    Colour5 colour{1, 1, 1};
    enum class Type { Point, Spot, Parallel, Cylinder } type = Type::Point;
    double radius = 30, falloff = 45, tightness = 0;
    double fadeDistance = 0, fadePower = 0;
    bool shadowless = false;
    /// area_light: the two axes, the grid size and POV-Ray's adaptive depth.
    bool area = false;
    Vec3d axis1, axis2;
    int size1 = 1, size2 = 1, adaptive = 0;
    bool jitter = false, circular = false, orient = false;
    /// looks_like's object, placed at the light (it casts no shadows); null without one.
    std::shared_ptr<const Object> looksLike;
    FileLoc loc;

    /// Applies a transformation after the ones already given, to the light and its looks_like.
    void transform(const Transform& t);
};

/// A geometric object or CSG node: a Glint shape type with its parameters in object space.
struct Object {
    /// Glint's shape type ("sphere", "union", ...).
    std::string type;
    ParamSet params;
    Transform worldFromObject;
    std::shared_ptr<const Texture> texture;
    std::shared_ptr<const Interior> interior;
    /// CSG operands (their worldFromObject is relative to this object), added by
    /// Parser::adopt, which keeps `nodes` and `height`.
    std::vector<Object> children;
    /// Nodes in this tree, this one included, and the longest path from here to a leaf, in
    /// nodes: what copying and emitting it costs (PovLimits::objects, kMaxObjectHeight).
    size_t nodes = 1;
    int height = 1;
    /// Light sources inside a CSG object (moved with it) and looks_like's object.
    std::vector<Light> lights;
    bool inverse = false, noShadow = false, hollow = false;
    /// A solid POV-Ray can be inside of: CSG needs this of its operands.
    bool solid = true;
    /// A poly with no container yet: its bounded_by or clipped_by gives one (objects.cpp).
    bool unbounded = false;
    FileLoc loc;

    /// Applies a transformation after the ones already given, to the object and its texture.
    void transform(const Transform& t);
};

struct Camera {
    // The projections of POV-Ray 3.7 that Glint's `screen` camera has.
    enum class Type {
        Perspective,
        Orthographic,
        Fisheye,
        Omnimax,
        UltraWideAngle,
        Panoramic,
        Cylinder1,
        Cylinder2,
        Cylinder3,
        Cylinder4,
        Spherical
    } type = Type::Perspective;
    Vec3d location{0, 0, 0}, direction{0, 0, 1}, up{0, 1, 0}, right{1.33, 0, 0}, sky{0, 1, 0};
    std::optional<Vec3d> lookAt;
    /// Degrees: the perspective field of view, or the other projections' angle (POV-Ray's
    /// default 90); a spherical camera's horizontal angle, with `verticalAngle` (default half
    /// of it).
    std::optional<double> angle;
    std::optional<double> verticalAngle;
    // Whether the camera block gave up or right: an orthographic camera given neither (or given
    // an angle) is sized from its distance to look_at.
    bool upGiven = false, rightGiven = false;
    Transform transform;
    FileLoc loc;
};

/// A POV-Ray function (`#declare F = function(a, b) { ... }`, or one of functions.inc's
/// internal ones), translated into the implicit shape's expression syntax
/// (plugins/shapes/implicit/parser.h), which an isosurface hands to that shape.
struct Function {
    /// The name the implicit shape calls it by: the declared name, unique in the scene.
    std::string name;
    std::vector<std::string> params;
    /// The body in the implicit's syntax, over `params`.
    std::string body;
    /// The functions the body calls, each once, in the order first called.
    std::vector<std::shared_ptr<const Function>> calls;
    /// What Glint cannot evaluate in it (f_noise3d, a pattern, ...), and where; empty when
    /// it can be evaluated.
    std::string unsupported;
    FileLoc unsupportedLoc;
    /// functions.inc's internal(N), or -1.
    int internal = -1;
    /// The longest chain of calls from here, this function included (kMaxFunctionDepth).
    int depth = 1;
    FileLoc loc;

    /// "name(a, b) = body", the implicit shape's form of a user function.
    std::string declaration() const;
};

struct Array;
struct Macro;

/// A value an expression or #declare produces.
struct Value {
    enum class Type {
        Float,
        Vector,
        Colour,
        String,
        Array,
        Object,
        Texture,
        Pigment,
        Finish,
        Interior,
        Transform,
        Camera,
        Light,
        ColourMap,
        Macro,
        Normal,
        RandomStream,
        Material,
        Function,
        /// A sky_sphere: its pigment (in `pigment`) with the sky's transformations folded in.
        SkySphere,
        /// What an unsupported declaration (function, spline, fog, ...) leaves behind.
        Unsupported
    };
    Type type = Type::Float;
    double f = 0;
    /// Vector (2 to 5 components, `dims`) and Colour (always 5: r, g, b, filter, transmit).
    std::array<double, 5> v{};
    int dims = 0;
    std::string s;
    std::shared_ptr<pov::Array> array;
    std::shared_ptr<const pov::Object> object;
    std::shared_ptr<const pov::Texture> texture;
    std::shared_ptr<const pov::Pigment> pigment;
    std::shared_ptr<const pov::Normal> normal;
    std::shared_ptr<const pov::Finish> finish;
    std::shared_ptr<const pov::Interior> interior;
    std::shared_ptr<const glint::Transform> transform;
    std::shared_ptr<const pov::Camera> camera;
    std::shared_ptr<const pov::Light> light;
    std::shared_ptr<const std::vector<MapEntry>> colourMap;
    std::shared_ptr<const pov::Macro> macro;
    std::shared_ptr<const pov::Function> function;
    /// RandomStream: the state of a seed() stream, shared by copies as POV-Ray shares it.
    std::shared_ptr<uint32_t> stream;

    static Value ofFloat(double f) {
        Value r;
        r.f = f;
        return r;
    }
    static Value ofVector(std::array<double, 5> v, int dims) {
        Value r;
        r.type = Type::Vector;
        r.v = v;
        r.dims = dims;
        return r;
    }
    static Value ofColour(const Colour5& c) {
        Value r;
        r.type = Type::Colour;
        r.v = {c.r, c.g, c.b, c.filter, c.transmit};
        r.dims = 5;
        return r;
    }
    static Value ofString(std::string s) {
        Value r;
        r.type = Type::String;
        r.s = std::move(s);
        return r;
    }
    bool isNumeric() const {
        return type == Type::Float || type == Type::Vector || type == Type::Colour;
    }
    Colour5 colour() const { return {v[0], v[1], v[2], v[3], v[4]}; }
};

/// What a value is, for messages ("float", "object").
const char* typeName(Value::Type type);

/// A POV-Ray array: its dimensions and its elements, row-major; an element never assigned is
/// empty (reading it is an error).
struct Array {
    std::vector<int> sizes;
    std::vector<std::optional<Value>> elements;

    /// The element at `indices` (as many as sizes, each in range).
    std::optional<Value>& at(const std::vector<int>& indices) {
        size_t flat = 0;
        for (size_t i = 0; i < sizes.size(); ++i)
            flat = flat * size_t(sizes[i]) + size_t(indices[i]);
        return elements[flat];
    }
};

/// A #macro: its parameter names and where its body lies in its file's tokens.
struct Macro {
    std::string name;
    std::vector<std::string> params;
    std::shared_ptr<const TokenList> tokens;
    size_t bodyStart = 0, bodyEnd = 0;
    FileLoc loc;
};

}  // namespace glint::pov
