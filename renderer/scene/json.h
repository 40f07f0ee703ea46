// SPDX-License-Identifier: Apache-2.0
// A JSON reader that keeps the file:line:column of every value and key. nlohmann::json parses
// faster but forgets positions, and every scene error must point at the offending key.
#pragma once

#include <glint/error.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glint::json {

enum class Type { Null, Bool, Number, String, Array, Object };

const char* typeName(Type type);

struct Value;
struct Member;

struct Value {
    Type type = Type::Null;
    FileLoc loc;
    bool boolean = false;
    double number = 0;
    /// True when the number was written without fraction or exponent.
    bool isInteger = false;
    std::string string;
    std::vector<Value> array;
    std::vector<Member> object;  // in file order; duplicate keys are a parse error

    bool isNull() const { return type == Type::Null; }
    bool isObject() const { return type == Type::Object; }
    bool isArray() const { return type == Type::Array; }
    bool isString() const { return type == Type::String; }
    bool isNumber() const { return type == Type::Number; }
    /// The member value named `key`, or nullptr.
    const Value* find(std::string_view key) const;
};

struct Member {
    std::string key;
    FileLoc keyLoc;
    Value value;
};

/// Parses `text`; errors are glint::Error at the offending position in `fileName`.
Value parse(std::string_view text, const std::string& fileName);
/// Reads and parses a file; a missing or unreadable file is an error naming it.
Value parseFile(const std::string& path);

}  // namespace glint::json
