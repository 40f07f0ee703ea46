// SPDX-License-Identifier: Apache-2.0
#include <glint/object.h>
#include <glint/params.h>

namespace glint {

const char* kindName(Kind kind) {
    switch (kind) {
        case Kind::Shape:
            return "shape";
        case Kind::Integrator:
            return "integrator";
        case Kind::Output:
            return "output";
        case Kind::Camera:
            return "camera";
        case Kind::Light:
            return "light";
        case Kind::Material:
            return "material";
        case Kind::Texture:
            return "texture";
    }
    return "unknown";
}

const char* paramTypeName(ParamType type) {
    switch (type) {
        case ParamType::Bool:
            return "bool";
        case ParamType::Int:
            return "int";
        case ParamType::Float:
            return "float";
        case ParamType::Vec3:
            return "vec3";
        case ParamType::Colour:
            return "colour";
        case ParamType::String:
            return "string";
        case ParamType::Transform:
            return "transform";
        case ParamType::FloatArray:
            return "float[]";
        case ParamType::IntArray:
            return "int[]";
        case ParamType::Vec3Array:
            return "vec3[]";
        case ParamType::StringArray:
            return "string[]";
        case ParamType::Reference:
            return "reference";
        case ParamType::Path:
            return "path";
        case ParamType::ShapeArray:
            return "shape[]";
        case ParamType::Point:
            return "point";
        case ParamType::Texture:
            return "texture";
        case ParamType::ColourOrTexture:
            return "colour/texture";
        case ParamType::ReferenceArray:
            return "reference[]";
    }
    return "unknown";
}

}  // namespace glint
