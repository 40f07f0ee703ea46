// SPDX-License-Identifier: Apache-2.0
#include "scene/param_set.h"

#include <algorithm>
#include <cmath>

namespace glint {

bool isWholeNumber(double v) {
    return std::isfinite(v) && v == std::trunc(v);
}

ParamValue ParamValue::ofNumber(double v, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::Number;
    p.loc = loc;
    p.number = v;
    p.isInteger = isWholeNumber(v);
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

ParamValue ParamValue::ofObject(ObjectDesc object, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::Object;
    p.loc = loc;
    p.object = std::make_shared<const ObjectDesc>(std::move(object));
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
    return ofNumbers(std::vector<double>(values.begin(), values.end()), loc);
}

ParamValue ParamValue::ofNumbers(std::vector<double>&& values, const FileLoc& loc) {
    ParamValue p;
    p.type = Type::Numbers;
    p.loc = loc;
    p.numbers = std::make_shared<const std::vector<double>>(std::move(values));
    return p;
}

size_t ParamValue::size() const {
    return isList() ? list.size() : isNumbers() ? numbers->size() : 0;
}

ParamValue ParamValue::element(size_t i) const {
    return isNumbers() ? ofNumber((*numbers)[i], loc) : list[i];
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
        case ParamValue::Type::Numbers:
            return "array";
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
    // Numbers and a List of the same numbers are the same value, however a front end held them.
    if (a.isArray() && b.isArray() && a.type != b.type) {
        if (a.size() != b.size()) return false;
        for (size_t i = 0; i < a.size(); ++i)
            if (!sameValue(a.element(i), b.element(i))) return false;
        return true;
    }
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
        case ParamValue::Type::Numbers:
            return a.numbers == b.numbers || *a.numbers == *b.numbers;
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
