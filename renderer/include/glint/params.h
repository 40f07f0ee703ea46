// SPDX-License-Identifier: Apache-2.0
// Typed, schema-checked parameters handed to a plugin factory.
#pragma once

#include <glint/error.h>
#include <glint/math.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

class Object;
class Texture;
struct ChildShape;
enum class IntersectMethod;

/// Parameter types a schema can declare. Values are stable: they are part of the plugin ABI.
enum class ParamType : uint32_t {
    Bool = 0,
    Int = 1,
    Float = 2,
    Vec3 = 3,
    Colour = 4,
    String = 5,
    Transform = 6,
    FloatArray = 7,
    IntArray = 8,
    Vec3Array = 9,
    StringArray = 10,
    /// The name of another scene object (e.g. a material), resolved before the factory runs.
    Reference = 11,
    /// A file name; relative names are resolved against the scene file's directory.
    Path = 12,
    /// A list of nested shape objects ({"type": ..., "transform": ..., parameters}), created by
    /// the host before the factory runs (the operands of CSG).
    ShapeArray = 13,
    /// A position in the shape's object space (a sphere's centre, a box's corners). The scene
    /// builder moves the object space of a shape with Point parameters to the first one given
    /// and hands every Point to the plugin relative to it, in double, while the placement takes
    /// the translation: a small shape written far from the origin is intersected in coordinates
    /// near zero. Read with getPoint().
    Point = 14,
    /// A nested texture object ({"type": "image", "file": ...}), created by the host before the
    /// factory runs; null when not given. Read with getTexture().
    Texture = 15,
    /// A colour, or a nested texture object in its place (the classic material's pigment).
    /// getTexture() returns the texture, or null when a colour was given; getColour() the
    /// colour, which must then have been given (or defaulted).
    ColourOrTexture = 16,
    /// A list of names of other scene objects (materials), each resolved before the factory
    /// runs as a Reference is (since ABI 12.0: the `layered` and `blend` materials' parts).
    ReferenceArray = 17,
};

/// Human-readable name of a parameter type ("float", "vec3[]", ...).
GLINT_API const char* paramTypeName(ParamType type);

/// One entry of a type's parameter schema: a plain struct so that it can cross the C boundary.
struct ParamSpec {
    const char* name;
    ParamType type;
    /// The default as JSON text ("1", "[0, 0, 0]", "\"box\""), or nullptr when the parameter is
    /// required. An empty array "[]" is a valid default for array types.
    const char* defaultJson;
    /// One line of documentation, shown by `glint describe`.
    const char* doc;
};

/// The parameters of one scene object, already checked against its schema: every key is
/// declared and every value has its declared type. Getters return the value given in the scene
/// or the schema's default, and record that the parameter was read: after the factory returns,
/// any parameter given but never read is reported as an error at its file:line.
class GLINT_API ParamDict {
  public:
    ParamDict();
    ~ParamDict();
    ParamDict(ParamDict&&) noexcept;
    ParamDict& operator=(ParamDict&&) noexcept;

    bool getBool(std::string_view name) const;
    int getInt(std::string_view name) const;
    /// Float parameters are kept in double as written; getFloat rounds once.
    float getFloat(std::string_view name) const;
    double getDouble(std::string_view name) const;
    Vec3f getVec3(std::string_view name) const;
    /// A Vec3 parameter in double, as written: positions far from the origin keep their
    /// digits until the host maps them into render space.
    Vec3d getVec3d(std::string_view name) const;
    Colour getColour(std::string_view name) const;
    std::string getString(std::string_view name) const;
    /// A Path parameter, already resolved against the scene file's directory.
    std::string getPath(std::string_view name) const;
    glint::Transform getTransform(std::string_view name) const;
    std::vector<float> getFloats(std::string_view name) const;
    std::vector<int> getInts(std::string_view name) const;
    std::vector<Vec3f> getVec3s(std::string_view name) const;
    std::vector<Vec3d> getVec3ds(std::string_view name) const;
    /// A Point parameter, relative to the shape's pivot (see ParamType::Point). getVec3 and
    /// getVec3d read Point parameters too.
    Vec3d getPoint(std::string_view name) const;
    std::vector<std::string> getStrings(std::string_view name) const;
    /// The object a Reference parameter names; nullptr when it has no value and no default.
    Object* getReference(std::string_view name) const;
    /// The objects a ReferenceArray parameter names, in its order.
    std::vector<Object*> getReferences(std::string_view name) const;
    /// The texture of a Texture parameter; nullptr when it was not given.
    const Texture* getTexture(std::string_view name) const;
    /// The shapes of a ShapeArray parameter, created and placed.
    std::vector<ChildShape> getShapes(std::string_view name) const;
    /// Reads a String parameter "method" that must be "robust" or "naive" (error otherwise).
    IntersectMethod getMethod(std::string_view name = "method") const;

    /// Maps the world space that positions and directions in these parameters are written in to
    /// render space. Cameras and lights apply it to their positions (in double); shapes do not
    /// need it: the host places them.
    const glint::Transform& renderFromWorld() const;
    /// A Vec3 position written in world space, mapped to render space in double and rounded once.
    Vec3f getRenderPoint(std::string_view name) const;
    /// A Vec3 direction written in world space, mapped to render space (not renormalised).
    Vec3f getRenderVector(std::string_view name) const;

    /// True when the scene gave this parameter explicitly (defaults do not count).
    bool given(std::string_view name) const;
    /// Where the parameter was written; the object's own location when it was not given.
    const FileLoc& loc(std::string_view name) const;
    /// Where the object that owns these parameters was written.
    const FileLoc& objectLoc() const;
    /// Throws glint::Error at the parameter's location: "parameter 'name': message".
    [[noreturn]] void error(std::string_view name, const std::string& message) const;

    /// Host side: the parameters given but never read.
    std::vector<std::string> unread() const;

    struct Impl;
    Impl& impl() { return *impl_; }
    const Impl& impl() const { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace glint
