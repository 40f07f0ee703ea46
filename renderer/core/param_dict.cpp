// SPDX-License-Identifier: Apache-2.0
// The SDK side of ParamDict: the getters plugins call.
#include "core/param_dict_impl.h"

#include <glint/object.h>

namespace glint {

const ParamEntry& ParamDict::Impl::lookup(std::string_view name, ParamType type) const {
    for (const ParamEntry& e : entries)
        if (e.name == name) {
            // A Point is a vec3 (relative to the pivot): getVec3 reads it too.
            // A colour-or-texture is read with either getter.
            bool compatible = e.type == type ||
                              (type == ParamType::Vec3 && e.type == ParamType::Point) ||
                              (e.type == ParamType::ColourOrTexture &&
                               (type == ParamType::Colour || type == ParamType::Texture));
            if (!compatible)
                throwError(objectLoc, "plugin '" + typeName + "' read parameter '" +
                                          std::string(name) + "' as " + paramTypeName(type) +
                                          " but declares it " + paramTypeName(e.type));
            e.read = true;
            return e;
        }
    throwError(objectLoc, "plugin '" + typeName + "' read parameter '" + std::string(name) +
                              "' that its schema does not declare");
}

const ParamEntry* ParamDict::Impl::find(std::string_view name) const {
    for (const ParamEntry& e : entries)
        if (e.name == name) return &e;
    return nullptr;
}

ParamDict::ParamDict() : impl_(std::make_unique<Impl>()) {}
ParamDict::~ParamDict() = default;
ParamDict::ParamDict(ParamDict&&) noexcept = default;
ParamDict& ParamDict::operator=(ParamDict&&) noexcept = default;

namespace {

template <typename T>
const T& valueOf(const ParamDict::Impl& impl, std::string_view name, ParamType type) {
    const ParamEntry& e = impl.lookup(name, type);
    if (!std::holds_alternative<T>(e.value))
        throwError(impl.objectLoc, "parameter '" + std::string(name) + "' of '" + impl.typeName +
                                       "' is required but was not given");
    return std::get<T>(e.value);
}

}  // namespace

bool ParamDict::getBool(std::string_view n) const {
    return valueOf<bool>(*impl_, n, ParamType::Bool);
}
int ParamDict::getInt(std::string_view n) const {
    return valueOf<int>(*impl_, n, ParamType::Int);
}
float ParamDict::getFloat(std::string_view n) const {
    return float(getDouble(n));
}
double ParamDict::getDouble(std::string_view n) const {
    return valueOf<double>(*impl_, n, ParamType::Float);
}
Vec3f ParamDict::getVec3(std::string_view n) const {
    return Vec3f(getVec3d(n));
}
Vec3d ParamDict::getVec3d(std::string_view n) const {
    return valueOf<Vec3d>(*impl_, n, ParamType::Vec3);
}
// getVec3 of a Point parameter: relative to the pivot, like getPoint.
Colour ParamDict::getColour(std::string_view n) const {
    const ParamEntry& e = impl_->lookup(n, ParamType::Colour);
    if (std::holds_alternative<const Texture*>(e.value))
        throwError(e.loc, "parameter '" + std::string(n) + "' of '" + impl_->typeName +
                              "' must be a colour here, not a texture");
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
    const auto& values = valueOf<std::vector<double>>(*impl_, n, ParamType::FloatArray);
    return {values.begin(), values.end()};
}
std::vector<int> ParamDict::getInts(std::string_view n) const {
    return valueOf<std::vector<int>>(*impl_, n, ParamType::IntArray);
}
std::vector<Vec3f> ParamDict::getVec3s(std::string_view n) const {
    const auto& values = getVec3ds(n);
    std::vector<Vec3f> out;
    out.reserve(values.size());
    for (const Vec3d& v : values) out.push_back(Vec3f(v));
    return out;
}
std::vector<Vec3d> ParamDict::getVec3ds(std::string_view n) const {
    return valueOf<std::vector<Vec3d>>(*impl_, n, ParamType::Vec3Array);
}
Vec3d ParamDict::getPoint(std::string_view n) const {
    return valueOf<Vec3d>(*impl_, n, ParamType::Point);
}
std::vector<std::string> ParamDict::getStrings(std::string_view n) const {
    return valueOf<std::vector<std::string>>(*impl_, n, ParamType::StringArray);
}
Object* ParamDict::getReference(std::string_view n) const {
    const ParamEntry& e = impl_->lookup(n, ParamType::Reference);
    return std::holds_alternative<Object*>(e.value) ? std::get<Object*>(e.value) : nullptr;
}
std::vector<Object*> ParamDict::getReferences(std::string_view n) const {
    return valueOf<std::vector<Object*>>(*impl_, n, ParamType::ReferenceArray);
}

const Texture* ParamDict::getTexture(std::string_view n) const {
    const ParamEntry& e = impl_->lookup(n, ParamType::Texture);
    return std::holds_alternative<const Texture*>(e.value) ? std::get<const Texture*>(e.value)
                                                           : nullptr;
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

const Transform& ParamDict::renderFromWorld() const {
    return impl_->renderFromWorld;
}

Vec3f ParamDict::getRenderPoint(std::string_view n) const {
    return Vec3f(impl_->renderFromWorld.point(getVec3d(n)));
}

Vec3f ParamDict::getRenderVector(std::string_view n) const {
    return Vec3f(impl_->renderFromWorld.vector(getVec3d(n)));
}

bool ParamDict::given(std::string_view name) const {
    const ParamEntry* e = impl_->find(name);
    return e && e->given;
}

const FileLoc& ParamDict::loc(std::string_view name) const {
    const ParamEntry* e = impl_->find(name);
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
    for (const ParamEntry& e : impl_->entries)
        if (e.given && !e.read) names.push_back(e.name);
    return names;
}

}  // namespace glint
