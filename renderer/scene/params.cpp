// SPDX-License-Identifier: Apache-2.0
#include "scene/param_builder.h"

#include <glint/object.h>
#include <glint/shape.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <variant>

namespace glint {

namespace {

struct Entry {
    std::string name;
    ParamType type;
    FileLoc loc;
    bool given = false;
    mutable bool read = false;
    std::variant<std::monostate, bool, int, float, Vec3f, Colour, std::string, Transform,
                 std::vector<float>, std::vector<int>, std::vector<Vec3f>, std::vector<std::string>,
                 Object*, std::vector<ChildShape>>
        value{};
};

}  // namespace

struct ParamDict::Impl {
    std::string typeName;
    FileLoc objectLoc;
    std::vector<Entry> entries;

    const Entry& lookup(std::string_view name, ParamType type) const {
        for (const Entry& e : entries)
            if (e.name == name) {
                if (e.type != type)
                    throwError(objectLoc, "plugin '" + typeName + "' read parameter '" +
                                              std::string(name) + "' as " + paramTypeName(type) +
                                              " but declares it " + paramTypeName(e.type));
                e.read = true;
                return e;
            }
        throwError(objectLoc, "plugin '" + typeName + "' read parameter '" + std::string(name) +
                                  "' that its schema does not declare");
    }
    const Entry* find(std::string_view name) const {
        for (const Entry& e : entries)
            if (e.name == name) return &e;
        return nullptr;
    }
};

ParamDict::ParamDict() : impl_(std::make_unique<Impl>()) {}
ParamDict::~ParamDict() = default;
ParamDict::ParamDict(ParamDict&&) noexcept = default;
ParamDict& ParamDict::operator=(ParamDict&&) noexcept = default;

template <typename T>
static const T& valueOf(const ParamDict::Impl& impl, std::string_view name, ParamType type) {
    const Entry& e = impl.lookup(name, type);
    if (!std::holds_alternative<T>(e.value))
        throwError(impl.objectLoc, "parameter '" + std::string(name) + "' of '" + impl.typeName +
                                       "' is required but was not given");
    return std::get<T>(e.value);
}

bool ParamDict::getBool(std::string_view n) const {
    return valueOf<bool>(*impl_, n, ParamType::Bool);
}
int ParamDict::getInt(std::string_view n) const {
    return valueOf<int>(*impl_, n, ParamType::Int);
}
float ParamDict::getFloat(std::string_view n) const {
    return valueOf<float>(*impl_, n, ParamType::Float);
}
Vec3f ParamDict::getVec3(std::string_view n) const {
    return valueOf<Vec3f>(*impl_, n, ParamType::Vec3);
}
Colour ParamDict::getColour(std::string_view n) const {
    return valueOf<Colour>(*impl_, n, ParamType::Colour);
}
std::string ParamDict::getString(std::string_view n) const {
    return valueOf<std::string>(*impl_, n, ParamType::String);
}
std::string ParamDict::getPath(std::string_view n) const {
    return valueOf<std::string>(*impl_, n, ParamType::Path);
}
Transform ParamDict::getTransform(std::string_view n) const {
    return valueOf<Transform>(*impl_, n, ParamType::Transform);
}
std::vector<float> ParamDict::getFloats(std::string_view n) const {
    return valueOf<std::vector<float>>(*impl_, n, ParamType::FloatArray);
}
std::vector<int> ParamDict::getInts(std::string_view n) const {
    return valueOf<std::vector<int>>(*impl_, n, ParamType::IntArray);
}
std::vector<Vec3f> ParamDict::getVec3s(std::string_view n) const {
    return valueOf<std::vector<Vec3f>>(*impl_, n, ParamType::Vec3Array);
}
std::vector<std::string> ParamDict::getStrings(std::string_view n) const {
    return valueOf<std::vector<std::string>>(*impl_, n, ParamType::StringArray);
}
Object* ParamDict::getReference(std::string_view n) const {
    const Entry& e = impl_->lookup(n, ParamType::Reference);
    return std::holds_alternative<Object*>(e.value) ? std::get<Object*>(e.value) : nullptr;
}

std::vector<ChildShape> ParamDict::getShapes(std::string_view n) const {
    return valueOf<std::vector<ChildShape>>(*impl_, n, ParamType::ShapeArray);
}

IntersectMethod ParamDict::getMethod(std::string_view n) const {
    std::string m = getString(n);
    if (m == "robust") return IntersectMethod::Robust;
    if (m == "naive") return IntersectMethod::Naive;
    error(n, "must be \"robust\" or \"naive\", not \"" + m + "\"");
}

bool ParamDict::given(std::string_view name) const {
    const Entry* e = impl_->find(name);
    return e && e->given;
}

const FileLoc& ParamDict::loc(std::string_view name) const {
    const Entry* e = impl_->find(name);
    return e && e->given ? e->loc : impl_->objectLoc;
}

const FileLoc& ParamDict::objectLoc() const {
    return impl_->objectLoc;
}

void ParamDict::error(std::string_view name, const std::string& message) const {
    throwError(loc(name),
               "parameter '" + std::string(name) + "' of '" + impl_->typeName + "': " + message);
}

std::vector<std::string> ParamDict::unread() const {
    std::vector<std::string> names;
    for (const Entry& e : impl_->entries)
        if (e.given && !e.read) names.push_back(e.name);
    return names;
}

// ---- Building from JSON ------------------------------------------------------------------------

namespace {

[[noreturn]] void typeError(const json::Value& v, std::string_view key, ParamType expected,
                            const std::string& detail = {}) {
    throwError(v.loc, "parameter '" + std::string(key) + "': expected " + paramTypeName(expected) +
                          (detail.empty() ? std::string(", got ") + json::typeName(v.type)
                                          : ", " + detail));
}

float toFloat(const json::Value& v, std::string_view key, ParamType type) {
    if (!v.isNumber()) typeError(v, key, type, std::string("got ") + json::typeName(v.type));
    if (std::abs(v.number) > double(std::numeric_limits<float>::max()))
        typeError(v, key, type, "value is out of float range");
    return float(v.number);
}

int toInt(const json::Value& v, std::string_view key, ParamType type) {
    if (!v.isNumber() || !v.isInteger)
        typeError(v, key, type,
                  v.isNumber() ? "got a non-integer number"
                               : std::string("got ") + json::typeName(v.type));
    if (v.number < double(std::numeric_limits<int>::min()) ||
        v.number > double(std::numeric_limits<int>::max()))
        typeError(v, key, type, "value is out of int range");
    return int(v.number);
}

Vec3f toVec3(const json::Value& v, std::string_view key, ParamType type) {
    if (!v.isArray() || v.array.size() != 3)
        typeError(v, key, type,
                  v.isArray()
                      ? "got an array of " + std::to_string(v.array.size()) + " values, need 3"
                      : std::string("got ") + json::typeName(v.type));
    return {toFloat(v.array[0], key, type), toFloat(v.array[1], key, type),
            toFloat(v.array[2], key, type)};
}

Vec3d numbers3(const json::Value& v, const char* op) {
    if (!v.isArray() || v.array.size() != 3)
        throwError(v.loc, std::string("transform '") + op + "' needs [x, y, z]");
    Vec3d r;
    for (int i = 0; i < 3; ++i) {
        if (!v.array[i].isNumber())
            throwError(v.array[i].loc, std::string("transform '") + op + "' needs numbers");
        r[i] = v.array[i].number;
    }
    return r;
}

Transform parseOperation(const json::Value& op) {
    if (!op.isObject() || op.object.size() != 1)
        throwError(op.loc,
                   "a transform operation is an object with one key: translate, scale, rotate, "
                   "rotate_x, rotate_y, rotate_z or matrix");
    const json::Member& m = op.object[0];
    const json::Value& v = m.value;
    try {
        if (m.key == "translate") return Transform::translate(numbers3(v, "translate"));
        if (m.key == "scale") {
            if (v.isNumber()) return Transform::scale({v.number, v.number, v.number});
            return Transform::scale(numbers3(v, "scale"));
        }
        if (m.key == "rotate") {
            if (!v.isArray() || v.array.size() != 4 ||
                !std::all_of(v.array.begin(), v.array.end(),
                             [](const json::Value& x) { return x.isNumber(); }))
                throwError(v.loc, "transform 'rotate' needs [degrees, axis_x, axis_y, axis_z]");
            return Transform::rotate(v.array[0].number,
                                     {v.array[1].number, v.array[2].number, v.array[3].number});
        }
        if (m.key == "rotate_x" || m.key == "rotate_y" || m.key == "rotate_z") {
            if (!v.isNumber()) throwError(v.loc, "transform '" + m.key + "' needs degrees");
            Vec3d axis{m.key == "rotate_x" ? 1.0 : 0.0, m.key == "rotate_y" ? 1.0 : 0.0,
                       m.key == "rotate_z" ? 1.0 : 0.0};
            return Transform::rotate(v.number, axis);
        }
        if (m.key == "matrix") {
            if (!v.isArray() || (v.array.size() != 16 && v.array.size() != 12))
                throwError(v.loc, "transform 'matrix' needs 16 (or 12) numbers, row-major");
            Matrix4 mat;
            for (size_t i = 0; i < v.array.size(); ++i) {
                if (!v.array[i].isNumber())
                    throwError(v.array[i].loc, "transform 'matrix' needs numbers");
                mat.m[i / 4][i % 4] = v.array[i].number;
            }
            return Transform(mat);
        }
    } catch (const std::domain_error& e) {
        throwError(v.loc, "transform '" + m.key + "': " + e.what());
    }
    throwError(m.keyLoc, "unknown transform operation '" + m.key +
                             "' (known: translate, scale, rotate, rotate_x, rotate_y, rotate_z, "
                             "matrix)");
}

Entry convert(const json::Value& v, const ParamSpec& spec, const ParamBuildOptions& options) {
    Entry e;
    e.name = spec.name;
    e.type = spec.type;
    e.loc = v.loc;
    std::string_view key = spec.name;
    switch (spec.type) {
        case ParamType::Bool:
            if (v.type != json::Type::Bool) typeError(v, key, spec.type);
            e.value = v.boolean;
            break;
        case ParamType::Int:
            e.value = toInt(v, key, spec.type);
            break;
        case ParamType::Float:
            e.value = toFloat(v, key, spec.type);
            break;
        case ParamType::Vec3:
            e.value = toVec3(v, key, spec.type);
            break;
        case ParamType::Colour:
            if (v.isNumber()) {
                e.value = Colour(toFloat(v, key, spec.type));
            } else {
                Vec3f c = toVec3(v, key, spec.type);
                e.value = Colour(c.x, c.y, c.z);
            }
            break;
        case ParamType::String:
            if (!v.isString()) typeError(v, key, spec.type);
            e.value = v.string;
            break;
        case ParamType::Path: {
            if (!v.isString()) typeError(v, key, spec.type, "a file name in quotes");
            std::filesystem::path p(v.string);
            if (p.is_relative() && !options.baseDirectory.empty() && !v.string.empty())
                p = std::filesystem::path(options.baseDirectory) / p;
            e.value = p.lexically_normal().string();
            break;
        }
        case ParamType::Transform:
            e.value = parseTransform(v);
            break;
        case ParamType::FloatArray: {
            if (!v.isArray()) typeError(v, key, spec.type);
            std::vector<float> out;
            out.reserve(v.array.size());
            for (const json::Value& x : v.array) out.push_back(toFloat(x, key, spec.type));
            e.value = std::move(out);
            break;
        }
        case ParamType::IntArray: {
            if (!v.isArray()) typeError(v, key, spec.type);
            std::vector<int> out;
            out.reserve(v.array.size());
            for (const json::Value& x : v.array) out.push_back(toInt(x, key, spec.type));
            e.value = std::move(out);
            break;
        }
        case ParamType::Vec3Array: {
            if (!v.isArray()) typeError(v, key, spec.type);
            std::vector<Vec3f> out;
            bool flat = !v.array.empty() && v.array[0].isNumber();
            if (flat) {
                if (v.array.size() % 3 != 0)
                    typeError(v, key, spec.type,
                              "a flat array needs a multiple of 3 numbers, got " +
                                  std::to_string(v.array.size()));
                out.reserve(v.array.size() / 3);
                for (size_t i = 0; i < v.array.size(); i += 3)
                    out.push_back({toFloat(v.array[i], key, spec.type),
                                   toFloat(v.array[i + 1], key, spec.type),
                                   toFloat(v.array[i + 2], key, spec.type)});
            } else {
                out.reserve(v.array.size());
                for (const json::Value& x : v.array) out.push_back(toVec3(x, key, spec.type));
            }
            e.value = std::move(out);
            break;
        }
        case ParamType::StringArray: {
            if (!v.isArray()) typeError(v, key, spec.type);
            std::vector<std::string> out;
            for (const json::Value& x : v.array) {
                if (!x.isString()) typeError(x, key, spec.type);
                out.push_back(x.string);
            }
            e.value = std::move(out);
            break;
        }
        case ParamType::Reference:
            if (!v.isString()) typeError(v, key, spec.type, "a name in quotes");
            if (!options.resolveReference)
                throwError(v.loc, "parameter '" + std::string(key) +
                                      "': references are not "
                                      "allowed here");
            e.value = options.resolveReference(v.string, v.loc);
            break;
        case ParamType::ShapeArray: {
            if (!v.isArray()) typeError(v, key, spec.type, "a list of shape objects");
            if (!options.createShape)
                throwError(v.loc, "parameter '" + std::string(key) +
                                      "': nested shapes are not allowed here");
            std::vector<ChildShape> out;
            for (const json::Value& x : v.array) {
                if (!x.isObject()) typeError(x, key, spec.type, "a list of shape objects");
                out.push_back(options.createShape(x));
            }
            e.value = std::move(out);
            break;
        }
    }
    return e;
}

}  // namespace

// Each operation is checked on its own, but a product of fine ones can still underflow to a
// singular matrix or leave the range that render space (single precision) can hold.
static void checkComposed(const Transform& t, const json::Value& value) {
    double det = t.determinant();
    bool finite = std::isfinite(det) && det != 0;
    for (const Matrix4* m : {&t.matrix(), &t.inverseMatrix()})
        for (int i = 0; i < 3 && finite; ++i)
            for (int j = 0; j < 4; ++j)
                finite =
                    finite && std::abs(m->m[i][j]) <= double(std::numeric_limits<float>::max());
    if (!finite) throwError(value.loc, "transform is singular or out of single-precision range");
}

Transform parseTransform(const json::Value& value) {
    if (value.isObject()) {
        Transform t = parseOperation(value);
        checkComposed(t, value);
        return t;
    }
    if (!value.isArray())
        throwError(value.loc, "a transform is an operation object or an array of them");
    Transform renderFromObject;
    for (const json::Value& op : value.array)
        renderFromObject = parseOperation(op) * renderFromObject;
    checkComposed(renderFromObject, value);
    return renderFromObject;
}

ParamDict buildParams(const json::Value& object, std::string_view typeName,
                      std::span<const ParamSpec> schema, const ParamBuildOptions& options) {
    if (!object.isObject()) throwError(object.loc, "expected an object");
    ParamDict dict;
    ParamDict::Impl& impl = dict.impl();
    impl.typeName = std::string(typeName);
    impl.objectLoc = object.loc;

    for (const json::Member& m : object.object) {
        if (std::find(options.reservedKeys.begin(), options.reservedKeys.end(), m.key) !=
            options.reservedKeys.end())
            continue;
        bool known = std::any_of(schema.begin(), schema.end(),
                                 [&](const ParamSpec& s) { return m.key == s.name; });
        if (!known) {
            std::string names;
            for (const ParamSpec& s : schema)
                names += (names.empty() ? "" : ", ") + std::string(s.name);
            throwError(m.keyLoc, "unknown parameter '" + m.key + "' for '" + std::string(typeName) +
                                     "' (known: " + (names.empty() ? "none" : names) + ")");
        }
    }

    for (const ParamSpec& spec : schema) {
        const json::Value* given = object.find(spec.name);
        if (given) {
            Entry e = convert(*given, spec, options);
            e.given = true;
            impl.entries.push_back(std::move(e));
        } else if (spec.defaultJson) {
            // Defaults come from the plugin: a malformed one is the plugin's fault, so name it.
            json::Value def = json::parse(
                spec.defaultJson, "<default of " + std::string(typeName) + "." + spec.name + ">");
            Entry e = spec.type == ParamType::Reference && def.isNull()
                          ? Entry{spec.name, spec.type, object.loc}
                          : convert(def, spec, options);
            e.loc = object.loc;
            impl.entries.push_back(std::move(e));
        } else {
            throwError(object.loc, "'" + std::string(typeName) + "' needs parameter '" + spec.name +
                                       "' (" + paramTypeName(spec.type) + ")");
        }
    }
    return dict;
}

void reportUnread(const ParamDict& params, std::string_view typeName) {
    std::vector<std::string> unread = params.unread();
    if (!unread.empty())
        throwError(params.loc(unread.front()), "parameter '" + unread.front() + "' of '" +
                                                   std::string(typeName) +
                                                   "' was given but never used");
}

}  // namespace glint
