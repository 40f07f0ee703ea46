// SPDX-License-Identifier: Apache-2.0
#include "scene/param_builder.h"

#include "core/param_dict_impl.h"
#include "scene/json.h"
#include "scene/json_values.h"

#include <glint/object.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <string>
#include <unordered_map>

namespace glint {

namespace {

using VT = ParamValue::Type;

[[noreturn]] void typeError(const ParamValue& v, std::string_view key, ParamType expected,
                            const std::string& detail = {}) {
    throwError(v.loc, "parameter '" + std::string(key) + "': expected " + paramTypeName(expected) +
                          (detail.empty() ? std::string(", got ") + valueTypeName(v.type)
                                          : ", " + detail));
}

[[noreturn]] void numberError(const FileLoc& loc, std::string_view key, ParamType expected,
                              const std::string& detail) {
    throwError(loc, "parameter '" + std::string(key) + "': expected " + paramTypeName(expected) +
                        ", " + detail);
}

// A number at `loc`, from a Number value or an element of Numbers.
double checkedNumber(double x, const FileLoc& loc, std::string_view key, ParamType type) {
    if (std::isnan(x)) numberError(loc, key, type, "value is not a number");
    // Kept in double, but a plugin may read it as float: it must fit.
    if (std::abs(x) > double(std::numeric_limits<float>::max()))
        numberError(loc, key, type, "value is out of float range");
    return x;
}

int checkedInt(double x, bool isInteger, const FileLoc& loc, std::string_view key, ParamType type) {
    if (!isInteger) numberError(loc, key, type, "got a non-integer number");
    if (x < double(std::numeric_limits<int>::min()) || x > double(std::numeric_limits<int>::max()))
        numberError(loc, key, type, "value is out of int range");
    return int(x);
}

double numberIn(const ParamValue& v, std::string_view key, ParamType type) {
    if (!v.isNumber()) typeError(v, key, type, std::string("got ") + valueTypeName(v.type));
    return checkedNumber(v.number, v.loc, key, type);
}

int toInt(const ParamValue& v, std::string_view key, ParamType type) {
    if (!v.isNumber()) typeError(v, key, type, std::string("got ") + valueTypeName(v.type));
    return checkedInt(v.number, v.isInteger, v.loc, key, type);
}

Vec3d toVec3(const ParamValue& v, std::string_view key, ParamType type) {
    if (!v.isArray() || v.size() != 3)
        typeError(v, key, type,
                  v.isArray() ? "got an array of " + std::to_string(v.size()) + " values, need 3"
                              : std::string("got ") + valueTypeName(v.type));
    if (v.isNumbers())
        return {checkedNumber((*v.numbers)[0], v.loc, key, type),
                checkedNumber((*v.numbers)[1], v.loc, key, type),
                checkedNumber((*v.numbers)[2], v.loc, key, type)};
    return {numberIn(v.list[0], key, type), numberIn(v.list[1], key, type),
            numberIn(v.list[2], key, type)};
}

// The numbers of a transform operation's array, which must have one of the sizes `sizes`.
std::vector<double> operationNumbers(const ParamValue& v, std::initializer_list<size_t> sizes,
                                     const std::string& op, const std::string& usage) {
    if (!v.isArray() || std::find(sizes.begin(), sizes.end(), v.size()) == sizes.end())
        throwError(v.loc, "transform '" + op + "' needs " + usage);
    if (v.isNumbers()) return *v.numbers;
    std::vector<double> out;
    for (const ParamValue& x : v.list) {
        if (!x.isNumber()) throwError(x.loc, "transform '" + op + "' needs numbers");
        out.push_back(x.number);
    }
    return out;
}

Vec3d numbers3(const ParamValue& v, const std::string& op) {
    std::vector<double> n = operationNumbers(v, {3}, op, "[x, y, z]");
    return {n[0], n[1], n[2]};
}

Transform parseOperation(const ParamValue& op) {
    if (op.type == VT::Transform) return op.transform;
    if (!op.isObject() || op.object->params.items().size() != 1)
        throwError(op.loc,
                   "a transform operation is an object with one key: translate, scale, rotate, "
                   "rotate_x, rotate_y, rotate_z or matrix");
    const Param& m = op.object->params.items()[0];
    const ParamValue& v = m.value;
    try {
        if (m.name == "translate") return Transform::translate(numbers3(v, "translate"));
        if (m.name == "scale") {
            if (v.isNumber()) return Transform::scale({v.number, v.number, v.number});
            return Transform::scale(numbers3(v, "scale"));
        }
        if (m.name == "rotate") {
            const std::string usage = "[degrees, axis_x, axis_y, axis_z]";
            if (v.isList() && !std::all_of(v.list.begin(), v.list.end(),
                                           [](const ParamValue& x) { return x.isNumber(); }))
                throwError(v.loc, "transform 'rotate' needs " + usage);
            std::vector<double> n = operationNumbers(v, {4}, "rotate", usage);
            return Transform::rotate(n[0], {n[1], n[2], n[3]});
        }
        if (m.name == "rotate_x" || m.name == "rotate_y" || m.name == "rotate_z") {
            if (!v.isNumber()) throwError(v.loc, "transform '" + m.name + "' needs degrees");
            Vec3d axis{m.name == "rotate_x" ? 1.0 : 0.0, m.name == "rotate_y" ? 1.0 : 0.0,
                       m.name == "rotate_z" ? 1.0 : 0.0};
            return Transform::rotate(v.number, axis);
        }
        if (m.name == "matrix") {
            std::vector<double> n =
                operationNumbers(v, {16, 12}, "matrix", "16 (or 12) numbers, row-major");
            Matrix4 mat;
            for (size_t i = 0; i < n.size(); ++i) mat.m[i / 4][i % 4] = n[i];
            return Transform(mat);
        }
    } catch (const std::domain_error& e) {
        throwError(v.loc, "transform '" + m.name + "': " + e.what());
    }
    throwError(m.nameLoc, "unknown transform operation '" + m.name +
                              "' (known: translate, scale, rotate, rotate_x, rotate_y, rotate_z, "
                              "matrix)");
}

// Each operation is checked on its own, but a product of fine ones can still underflow to a
// singular matrix or leave the range that render space (single precision) can hold.
void checkComposed(const Transform& t, const ParamValue& value) {
    double det = t.determinant();
    bool finite = std::isfinite(det) && det != 0;
    for (const Matrix4* m : {&t.matrix(), &t.inverseMatrix()})
        for (int i = 0; i < 3 && finite; ++i)
            for (int j = 0; j < 4; ++j)
                finite =
                    finite && std::abs(m->m[i][j]) <= double(std::numeric_limits<float>::max());
    if (!finite) throwError(value.loc, "transform is singular or out of single-precision range");
}

std::string resolvePath(const ParamValue& v) {
    std::filesystem::path p(v.string);
    // Relative to the file that wrote it, wherever the front end found that file.
    if (p.is_relative() && !v.string.empty() && !v.loc.file.empty() && v.loc.file.front() != '<')
        p = std::filesystem::absolute(v.loc.file).parent_path() / p;
    return p.lexically_normal().string();
}

ParamEntry convert(const ParamValue& v, const ParamSpec& spec, const ParamBuildOptions& options) {
    ParamEntry e;
    e.name = spec.name;
    e.type = spec.type;
    e.loc = v.loc;
    std::string_view key = spec.name;
    switch (spec.type) {
        case ParamType::Bool:
            if (v.type != VT::Bool) typeError(v, key, spec.type);
            e.value = v.boolean;
            break;
        case ParamType::Int:
            e.value = toInt(v, key, spec.type);
            break;
        case ParamType::Float:
            e.value = numberIn(v, key, spec.type);
            break;
        case ParamType::Vec3:
            e.value = toVec3(v, key, spec.type);
            break;
        case ParamType::Point:
            e.value = toVec3(v, key, spec.type) - options.pivot;
            break;
        case ParamType::ColourOrTexture:
            if (v.isObject()) {
                if (!options.createTexture)
                    throwError(v.loc, "parameter '" + std::string(key) +
                                          "': textures are not allowed here");
                e.value = options.createTexture(*v.object);
                break;
            }
            [[fallthrough]];
        case ParamType::Colour:
            if (v.isNumber()) {
                e.value = Colour(float(numberIn(v, key, spec.type)));
            } else {
                Vec3f c(toVec3(v, key, spec.type));
                e.value = Colour(c.x, c.y, c.z);
            }
            break;
        case ParamType::String:
            if (!v.isString()) typeError(v, key, spec.type);
            e.value = v.string;
            break;
        case ParamType::Path:
            if (!v.isString()) typeError(v, key, spec.type, "a file name in quotes");
            e.value = resolvePath(v);
            break;
        case ParamType::Transform:
            e.value = transformFromValue(v);
            break;
        case ParamType::FloatArray: {
            if (!v.isArray()) typeError(v, key, spec.type);
            std::vector<double> out;
            out.reserve(v.size());
            if (v.isNumbers())
                for (double x : *v.numbers) out.push_back(checkedNumber(x, v.loc, key, spec.type));
            else
                for (const ParamValue& x : v.list) out.push_back(numberIn(x, key, spec.type));
            e.value = std::move(out);
            break;
        }
        case ParamType::IntArray: {
            if (!v.isArray()) typeError(v, key, spec.type);
            std::vector<int> out;
            out.reserve(v.size());
            if (v.isNumbers())
                for (double x : *v.numbers)
                    out.push_back(checkedInt(x, isWholeNumber(x), v.loc, key, spec.type));
            else
                for (const ParamValue& x : v.list) out.push_back(toInt(x, key, spec.type));
            e.value = std::move(out);
            break;
        }
        case ParamType::Vec3Array: {
            if (!v.isArray()) typeError(v, key, spec.type);
            std::vector<Vec3d> out;
            bool flat = v.isNumbers() || (!v.list.empty() && v.list[0].isNumber());
            if (flat && v.size() % 3 != 0)
                typeError(
                    v, key, spec.type,
                    "a flat array needs a multiple of 3 numbers, got " + std::to_string(v.size()));
            if (v.isNumbers()) {
                const std::vector<double>& n = *v.numbers;
                out.reserve(n.size() / 3);
                for (size_t i = 0; i < n.size(); i += 3)
                    out.push_back({checkedNumber(n[i], v.loc, key, spec.type),
                                   checkedNumber(n[i + 1], v.loc, key, spec.type),
                                   checkedNumber(n[i + 2], v.loc, key, spec.type)});
            } else if (flat) {
                out.reserve(v.list.size() / 3);
                for (size_t i = 0; i < v.list.size(); i += 3)
                    out.push_back({numberIn(v.list[i], key, spec.type),
                                   numberIn(v.list[i + 1], key, spec.type),
                                   numberIn(v.list[i + 2], key, spec.type)});
            } else {
                out.reserve(v.list.size());
                for (const ParamValue& x : v.list) out.push_back(toVec3(x, key, spec.type));
            }
            e.value = std::move(out);
            break;
        }
        case ParamType::StringArray: {
            if (!v.isList())
                typeError(v, key, spec.type, v.isNumbers() ? "got an array of numbers" : "");
            std::vector<std::string> out;
            for (const ParamValue& x : v.list) {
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
        case ParamType::ReferenceArray: {
            if (!v.isList())
                typeError(v, key, spec.type, v.isNumbers() ? "got an array of numbers" : "");
            std::vector<Object*> out;
            for (const ParamValue& x : v.list) {
                if (!x.isString()) typeError(x, key, spec.type, "a list of names in quotes");
                if (!options.resolveReference)
                    throwError(x.loc, "parameter '" + std::string(key) +
                                          "': references are not allowed here");
                out.push_back(options.resolveReference(x.string, x.loc));
            }
            e.value = std::move(out);
            break;
        }
        case ParamType::ShapeArray: {
            if (!v.isList()) typeError(v, key, spec.type, "a list of shape objects");
            if (!options.createShape)
                throwError(v.loc, "parameter '" + std::string(key) +
                                      "': nested shapes are not allowed here");
            std::vector<ChildShape> out;
            for (const ParamValue& x : v.list) {
                if (!x.isObject()) typeError(x, key, spec.type, "a list of shape objects");
                out.push_back(options.createShape(*x.object));
            }
            e.value = std::move(out);
            break;
        }
        case ParamType::Texture:
            if (!v.isObject()) typeError(v, key, spec.type, "a texture object {\"type\": ...}");
            if (!options.createTexture)
                throwError(v.loc,
                           "parameter '" + std::string(key) + "': textures are not allowed here");
            e.value = options.createTexture(*v.object);
            break;
    }
    return e;
}

/// A plugin's default for one parameter, parsed from its JSON the first time any object of
/// that type is created: a scene makes many objects of few types, and parsing each default
/// again for each of them cost more than the rest of building their parameters. The key holds
/// the type, the name and the text, so a parse error or a value names the plugin whose default
/// it is, and a plugin loaded later with other defaults under the same names gets its own.
const ParamValue& parsedDefault(std::string_view typeName, const ParamSpec& spec) {
    static std::mutex mutex;
    static std::unordered_map<std::string, ParamValue> cache;
    std::string key = std::string(typeName) + '.' + spec.name + '\0' + spec.defaultJson;
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    // Defaults come from the plugin: a malformed one is the plugin's fault, so name it.
    ParamValue value = fromJson(json::parse(
        spec.defaultJson, "<default of " + std::string(typeName) + "." + spec.name + ">"));
    // References into an unordered_map survive later insertions.
    return cache.emplace(std::move(key), std::move(value)).first->second;
}

}  // namespace

Transform transformFromValue(const ParamValue& value) {
    if (value.isObject() || value.type == VT::Transform) {
        Transform t = parseOperation(value);
        checkComposed(t, value);
        return t;
    }
    if (!value.isList())
        throwError(value.loc,
                   std::string("a transform is an operation object or an array of them") +
                       (value.isNumbers() ? ", not of numbers" : ""));
    Transform renderFromObject;
    for (const ParamValue& op : value.list)
        renderFromObject = parseOperation(op) * renderFromObject;
    checkComposed(renderFromObject, value);
    return renderFromObject;
}

ParamDict buildParams(const ParamSet& params, const FileLoc& objectLoc, std::string_view typeName,
                      std::span<const ParamSpec> schema, const ParamBuildOptions& options) {
    ParamDict dict;
    ParamDict::Impl& impl = dict.impl();
    impl.typeName = std::string(typeName);
    impl.objectLoc = objectLoc;
    impl.renderFromWorld = options.renderFromWorld;
    impl.entries.reserve(schema.size());

    for (const Param& m : params.items()) {
        bool known = std::any_of(schema.begin(), schema.end(),
                                 [&](const ParamSpec& s) { return m.name == s.name; });
        if (!known) {
            std::string names;
            for (const ParamSpec& s : schema)
                names += (names.empty() ? "" : ", ") + std::string(s.name);
            throwError(m.nameLoc, "unknown parameter '" + m.name + "' for '" +
                                      std::string(typeName) +
                                      "' (known: " + (names.empty() ? "none" : names) + ")");
        }
    }

    for (const ParamSpec& spec : schema) {
        const Param* given = params.find(spec.name);
        if (given) {
            ParamEntry e = convert(given->value, spec, options);
            e.given = true;
            impl.entries.push_back(std::move(e));
        } else if (spec.defaultJson) {
            const ParamValue& def = parsedDefault(typeName, spec);
            bool nullable = spec.type == ParamType::Reference || spec.type == ParamType::Texture;
            ParamEntry e = nullable && def.type == VT::Null
                               ? ParamEntry{spec.name, spec.type, objectLoc}
                               : convert(def, spec, options);
            e.loc = objectLoc;
            impl.entries.push_back(std::move(e));
        } else {
            throwError(objectLoc, "'" + std::string(typeName) + "' needs parameter '" + spec.name +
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
