// SPDX-License-Identifier: Apache-2.0
#include "scene/json_values.h"

#include <algorithm>

namespace glint {

ParamValue fromJson(const json::Value& v) {
    ParamValue p;
    p.loc = v.loc;
    switch (v.type) {
        case json::Type::Null:
            break;
        case json::Type::Bool:
            p = ParamValue::ofBool(v.boolean, v.loc);
            break;
        case json::Type::Number:
            p = ParamValue::ofNumber(v.number, v.loc);
            p.isInteger = v.isInteger;
            break;
        case json::Type::String:
            p = ParamValue::ofString(v.string, v.loc);
            break;
        case json::Type::Array: {
            std::vector<ParamValue> items;
            items.reserve(v.array.size());
            for (const json::Value& x : v.array) items.push_back(fromJson(x));
            p = ParamValue::ofList(std::move(items), v.loc);
            break;
        }
        case json::Type::Object: {
            auto desc = std::make_shared<ObjectDesc>();
            desc->loc = v.loc;
            desc->typeLoc = v.loc;
            for (const json::Member& m : v.object) {
                if (m.key == "type" && m.value.isString()) {
                    desc->type = m.value.string;
                    desc->typeLoc = m.value.loc;
                    continue;
                }
                desc->params.add(m.key, m.keyLoc, fromJson(m.value));
            }
            p.type = ParamValue::Type::Object;
            p.object = std::move(desc);
            break;
        }
    }
    return p;
}

ObjectDesc objectFromJson(const json::Value& v, std::string_view kind,
                          std::span<const std::string_view> skipKeys, bool needsType) {
    if (!v.isObject()) throwError(v.loc, "expected a " + std::string(kind) + " object");
    ObjectDesc desc;
    desc.loc = v.loc;
    desc.typeLoc = v.loc;
    const json::Value* type = v.find("type");
    if (type) {
        if (!type->isString()) throwError(type->loc, "\"type\" must be a string");
        desc.type = type->string;
        desc.typeLoc = type->loc;
    } else if (needsType) {
        throwError(v.loc, std::string(kind) + " needs a \"type\"");
    }
    for (const json::Member& m : v.object) {
        if (m.key == "type" || std::find(skipKeys.begin(), skipKeys.end(), m.key) != skipKeys.end())
            continue;
        desc.params.add(m.key, m.keyLoc, fromJson(m.value));
    }
    return desc;
}

}  // namespace glint
