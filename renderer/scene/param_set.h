// SPDX-License-Identifier: Apache-2.0
// The format-neutral description of scene objects that every scene front end (Glint's JSON,
// glTF, POV-Ray SDL) fills: a type name and a set of (name, source location, value) parameters.
// Values are kept as the front end read them, numbers in double, and are checked against the
// plugin's schema only when the host creates the object, so that every front end gets the same
// schema checks and file:line:col messages.
#pragma once

#include <glint/error.h>
#include <glint/math.h>

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct ObjectDesc;

/// A parameter value before it meets a schema.
struct ParamValue {
    enum class Type { Null, Bool, Number, String, List, Object, Transform, Numbers };
    Type type = Type::Null;
    /// Where the value was written.
    FileLoc loc;
    bool boolean = false;
    double number = 0;
    /// True when the number was written as a whole number (Int parameters accept only those).
    bool isInteger = false;
    std::string string;
    std::vector<ParamValue> list;
    /// Type::Object: a nested object, such as a CSG operand or one of Glint's transform
    /// operations ({"translate": [x, y, z]}).
    std::shared_ptr<const ObjectDesc> object;
    /// Type::Transform: a placement the front end composed itself (POV-Ray's and glTF's
    /// transforms have their own syntax).
    Transform transform;
    /// Type::Numbers: a list of numbers held as one shared array with one location for all of
    /// them, 8 bytes a number instead of a ParamValue each: how a front end hands over bulk data
    /// (a glTF mesh's millions of coordinates and indices). It is read wherever a list of
    /// numbers is, with the same checks, reported at `loc`; a whole number counts as an integer.
    std::shared_ptr<const std::vector<double>> numbers;

    static ParamValue ofNumber(double v, const FileLoc& loc);
    static ParamValue ofString(std::string v, const FileLoc& loc);
    static ParamValue ofBool(bool v, const FileLoc& loc);
    static ParamValue ofTransform(const Transform& t, const FileLoc& loc);
    static ParamValue ofList(std::vector<ParamValue> items, const FileLoc& loc);
    /// A nested object (a texture in a material's parameters).
    static ParamValue ofObject(ObjectDesc object, const FileLoc& loc);
    /// A list of numbers (Type::Numbers): vec3 values and flat arrays.
    static ParamValue ofNumbers(std::span<const double> values, const FileLoc& loc);
    static ParamValue ofNumbers(std::vector<double>&& values, const FileLoc& loc);

    bool isNumber() const { return type == Type::Number; }
    bool isString() const { return type == Type::String; }
    bool isList() const { return type == Type::List; }
    bool isNumbers() const { return type == Type::Numbers; }
    bool isObject() const { return type == Type::Object; }
    /// A List or Numbers: what array parameters accept.
    bool isArray() const { return isList() || isNumbers(); }
    /// The elements of a List or Numbers (0 for other values).
    size_t size() const;
    /// Element `i` of a List, or of Numbers as a Number at the array's location.
    ParamValue element(size_t i) const;
};

/// Whether `v` is a finite whole number: what an Int parameter accepts from Numbers, and the
/// isInteger of ofNumber.
bool isWholeNumber(double v);

/// What a value is, for messages: "number", "list", ...
const char* valueTypeName(ParamValue::Type type);

struct Param {
    std::string name;
    /// Where the name was written (an unknown parameter is reported here).
    FileLoc nameLoc;
    ParamValue value;
};

/// The parameters of one object, in the order written. Names are unique.
class ParamSet {
  public:
    /// Adds a parameter; a name given twice is an error at the second one.
    void add(std::string name, const FileLoc& nameLoc, ParamValue value);
    const Param* find(std::string_view name) const;
    const std::vector<Param>& items() const { return items_; }
    bool empty() const { return items_.empty(); }

  private:
    std::vector<Param> items_;
};

/// One scene object as a front end describes it.
struct ObjectDesc {
    /// The plugin type ("sphere"); empty for plain nested values such as transform operations.
    std::string type;
    /// Where the object was written, and where its type was named.
    FileLoc loc, typeLoc;
    ParamSet params;
};

/// True when two values are equal as values (locations are ignored): how the scene builder
/// recognises two shapes that read the same file as one asset.
bool sameValue(const ParamValue& a, const ParamValue& b);
bool sameParams(const ParamSet& a, const ParamSet& b);

}  // namespace glint
