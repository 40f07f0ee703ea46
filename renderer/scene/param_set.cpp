// SPDX-License-Identifier: Apache-2.0
#include "scene/param_set.h"

#include <algorithm>

namespace glint {

ParamValue ParamValue::ofNumber(double v, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::Number;
    p.loc = loc;
    p.number = v;
    p.isInteger = v == double(int64_t(v));
    return p;
}

ParamValue ParamValue::ofString(std::string v, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::String;
    p.loc = loc;
    p.string = std::move(v);
    return p;
}

ParamValue ParamValue::ofBool(bool v, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::Bool;
    p.loc = loc;
    p.boolean = v;
    return p;
}

ParamValue ParamValue::ofTransform(const Transform& t, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::Transform;
    p.loc = loc;
    p.transform = t;
    return p;
}

ParamValue ParamValue::ofList(std::vector<ParamValue> items, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::List;
    p.loc = loc;
    p.list = std::move(items);
    return p;
}

ParamValue ParamValue::ofNumbers(std::span<const double> values, const FileLoc& loc) {
    std::vector<ParamValue> items;
    items.reserve(values.size());
    for (double v : values) items.push_back(ofNumber(v, loc));
    return ofList(std::move(items), loc);
}

const char* valueTypeName(ParamValue::Type type) {
    switch (type) {
        case ParamValue::Type::Null:
            return "null";
        case ParamValue::Type::Bool:
            return "bool";
        case ParamValue::Type::Number:
            return "number";
        case ParamValue::Type::String:
            return "string";
        case ParamValue::Type::List:
            return "array";
        case ParamValue::Type::Object:
            return "object";
        case ParamValue::Type::Transform:
            return "transform";
    }
    return "?";
}

void ParamSet::add(std::string name, const FileLoc& nameLoc, ParamValue value) {
    if (find(name)) throwError(nameLoc, "parameter '" + name + "' is given twice");
    items_.push_back({std::move(name), nameLoc, std::move(value)});
}

const Param* ParamSet::find(std::string_view name) const {
    for (const Param& p : items_)
        if (p.name == name) return &p;
    return nullptr;
}

bool sameValue(const ParamValue& a, const ParamValue& b) {
    if (a.type != b.type) return false;
    switch (a.type) {
        case ParamValue::Type::Null:
            return true;
        case ParamValue::Type::Bool:
            return a.boolean == b.boolean;
        case ParamValue::Type::Number:
            return a.number == b.number && a.isInteger == b.isInteger;
        case ParamValue::Type::String:
            return a.string == b.string;
        case ParamValue::Type::List:
            return std::equal(a.list.begin(), a.list.end(), b.list.begin(), b.list.end(),
                              sameValue);
        case ParamValue::Type::Object:
            return a.object->type == b.object->type &&
                   sameParams(a.object->params, b.object->params);
        case ParamValue::Type::Transform:
            return a.transform == b.transform;
    }
    return false;
}

bool sameParams(const ParamSet& a, const ParamSet& b) {
    if (a.items().size() != b.items().size()) return false;
    for (const Param& p : a.items()) {
        const Param* q = b.find(p.name);
        if (!q || !sameValue(p.value, q->value)) return false;
    }
    return true;
}

}  // namespace glint
