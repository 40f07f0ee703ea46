// SPDX-License-Identifier: Apache-2.0
// POV-Ray's built-in functions (sin ... vrotate, str, concat, rand, ...), called from
// expressions.cpp's primaries.
#include "scene/pov/parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace glint::pov {

namespace {

constexpr double kPovPi = 3.1415926535897932384626;

// POV-Ray's left-handed rotations are the usual matrices in its coordinates: x, then y, then z.
Vec3d rotateXyz(Vec3d p, const Vec3d& degrees) {
    auto rad = [](double d) { return d * kPovPi / 180; };
    double c = std::cos(rad(degrees.x)), s = std::sin(rad(degrees.x));
    p = {p.x, p.y * c - p.z * s, p.y * s + p.z * c};
    c = std::cos(rad(degrees.y)), s = std::sin(rad(degrees.y));
    p = {p.x * c + p.z * s, p.y, -p.x * s + p.z * c};
    c = std::cos(rad(degrees.z)), s = std::sin(rad(degrees.z));
    return {p.x * c - p.y * s, p.x * s + p.y * c, p.z};
}

Vec3d axisRotate(const Vec3d& p, Vec3d axis, double degrees) {
    double len = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    axis = {axis.x / len, axis.y / len, axis.z / len};
    double a = degrees * kPovPi / 180, c = std::cos(a), s = std::sin(a);
    double d = axis.x * p.x + axis.y * p.y + axis.z * p.z;
    Vec3d k{axis.y * p.z - axis.z * p.y, axis.z * p.x - axis.x * p.z, axis.x * p.y - axis.y * p.x};
    return {p.x * c + k.x * s + axis.x * d * (1 - c), p.y * c + k.y * s + axis.y * d * (1 - c),
            p.z * c + k.z * s + axis.z * d * (1 - c)};
}

}  // namespace

// POV-Ray's str(value, length, precision): a negative length pads with zeros, a negative
// precision means 6 digits.
std::string formatNumber(double v, double length, double precision) {
    // snprintf writes at most the buffer: wider or longer requests only need to be defined.
    int p = precision < 0 ? 6 : truncateTo<int>(std::min(precision, 400.0));
    int l = truncateTo<int>(std::min(std::abs(length), 400.0));
    char buf[512];
    if (length < 0)
        std::snprintf(buf, sizeof buf, "%0*.*f", l, p, v);
    else
        std::snprintf(buf, sizeof buf, "%*.*f", l, p, v);
    return buf;
}

Value Parser::parseFunction(const Token& name) {
    const std::string& f = name.text;
    expect("(");
    if (f == "defined") {
        Token id = expectIdentifier("an identifier");
        expect(")");
        return Value::ofFloat(lookup(id.text) ? 1 : 0);
    }
    if (f == "dimensions" || f == "dimension_size") {
        Token id = expectIdentifier("an array");
        const Value* v = lookup(id.text);
        if (!v || v->type != Value::Type::Array) fail(id.loc, "'" + id.text + "' is not an array");
        std::shared_ptr<Array> a = v->array;
        double r = double(a->sizes.size());
        if (f == "dimension_size") {
            expect(",");
            double d = parseFloat();
            int k = truncateTo<int>(d);
            r = k >= 1 && size_t(k) <= a->sizes.size() ? a->sizes[size_t(k - 1)] : 0;
        }
        expect(")");
        return Value::ofFloat(r);
    }
    std::vector<Value> args;
    std::vector<FileLoc> locs;
    if (!peek().is(")")) {
        do {
            locs.push_back(peek().loc);
            args.push_back(parseExpression());
        } while (accept(","));
    }
    expect(")");
    auto arity = [&](size_t lo, size_t hi) {
        if (args.size() < lo || args.size() > hi)
            fail(name.loc, f + "() takes " +
                               (lo == hi ? std::to_string(lo)
                                         : std::to_string(lo) + " to " + std::to_string(hi)) +
                               " argument(s), given " + std::to_string(args.size()));
    };
    auto num = [&](size_t i) {
        const Value& a = args[i];
        if (a.type == Value::Type::Float) return a.f;
        if (a.type == Value::Type::Vector || a.type == Value::Type::Colour) return a.v[0];
        fail(locs[i], f + "() needs a float here, not a " + typeName(a.type));
    };
    auto vec3 = [&](size_t i) {
        const Value& a = args[i];
        if (a.type == Value::Type::Float) return Vec3d{a.f, a.f, a.f};
        if (a.type == Value::Type::Vector || a.type == Value::Type::Colour)
            return Vec3d{a.v[0], a.v[1], a.v[2]};
        fail(locs[i], f + "() needs a vector here, not a " + typeName(a.type));
    };
    auto str = [&](size_t i) {
        if (args[i].type != Value::Type::String)
            fail(locs[i], f + "() needs a string here, not a " + typeName(args[i].type));
        return args[i].s;
    };
    auto ofVec = [](const Vec3d& v) { return Value::ofVector({v.x, v.y, v.z, 0, 0}, 3); };
    using Fn = double (*)(double);
    static const std::map<std::string, Fn> kUnary = {
        {"abs", [](double a) { return std::abs(a); }},
        {"acos", [](double a) { return std::acos(a); }},
        {"acosh", [](double a) { return std::acosh(a); }},
        {"asin", [](double a) { return std::asin(a); }},
        {"asinh", [](double a) { return std::asinh(a); }},
        {"atan", [](double a) { return std::atan(a); }},
        {"atanh", [](double a) { return std::atanh(a); }},
        {"ceil", [](double a) { return std::ceil(a); }},
        {"cos", [](double a) { return std::cos(a); }},
        {"cosh", [](double a) { return std::cosh(a); }},
        {"degrees", [](double a) { return a * 180 / kPovPi; }},
        {"exp", [](double a) { return std::exp(a); }},
        {"floor", [](double a) { return std::floor(a); }},
        {"int", [](double a) { return std::trunc(a); }},
        {"ln", [](double a) { return std::log(a); }},
        {"log", [](double a) { return std::log10(a); }},
        {"radians", [](double a) { return a * kPovPi / 180; }},
        {"sin", [](double a) { return std::sin(a); }},
        {"sinh", [](double a) { return std::sinh(a); }},
        {"sqrt", [](double a) { return std::sqrt(a); }},
        {"tan", [](double a) { return std::tan(a); }},
        {"tanh", [](double a) { return std::tanh(a); }},
    };
    if (auto it = kUnary.find(f); it != kUnary.end()) {
        arity(1, 1);
        return Value::ofFloat(it->second(num(0)));
    }
    if (f == "atan2") return arity(2, 2), Value::ofFloat(std::atan2(num(0), num(1)));
    if (f == "pow") return arity(2, 2), Value::ofFloat(std::pow(num(0), num(1)));
    if (f == "mod") return arity(2, 2), Value::ofFloat(std::fmod(num(0), num(1)));
    if (f == "div") return arity(2, 2), Value::ofFloat(std::trunc(num(0) / num(1)));
    if (f == "min" || f == "max") {
        arity(1, 1000);
        double r = num(0);
        for (size_t i = 1; i < args.size(); ++i)
            r = f == "min" ? std::min(r, num(i)) : std::max(r, num(i));
        return Value::ofFloat(r);
    }
    if (f == "select") {
        arity(3, 4);
        double a = num(0);
        if (args.size() == 3) return a < 0 ? args[1] : args[2];
        return a < 0 ? args[1] : a == 0 ? args[2] : args[3];
    }
    if (f == "seed") {
        arity(1, 1);
        Value r;
        r.type = Value::Type::RandomStream;
        // POV-Ray keeps the seed as an unsigned int: negative seeds wrap.
        r.stream = std::make_shared<uint32_t>(uint32_t(truncateTo<int64_t>(num(0))));
        return r;
    }
    if (f == "rand") {
        arity(1, 1);
        if (args[0].type != Value::Type::RandomStream)
            fail(locs[0], "rand() needs a stream made by seed()");
        // POV-Ray's generator (randomsequence.cpp): a 32-bit linear congruential step.
        uint32_t& s = *args[0].stream;
        s = s * 1812433253u + 12345u;
        return Value::ofFloat(double(s) / double(0xFFFFFFFFu));
    }
    if (f == "vlength") {
        arity(1, 1);
        Vec3d v = vec3(0);
        return Value::ofFloat(std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
    }
    if (f == "vnormalize") {
        arity(1, 1);
        Vec3d v = vec3(0);
        double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (l == 0) return ofVec({0, 0, 0});
        return ofVec({v.x / l, v.y / l, v.z / l});
    }
    if (f == "vdot") {
        arity(2, 2);
        Vec3d a = vec3(0), b = vec3(1);
        return Value::ofFloat(a.x * b.x + a.y * b.y + a.z * b.z);
    }
    if (f == "vcross") {
        arity(2, 2);
        Vec3d a = vec3(0), b = vec3(1);
        return ofVec({a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x});
    }
    if (f == "vrotate") return arity(2, 2), ofVec(rotateXyz(vec3(0), vec3(1)));
    if (f == "vaxis_rotate") return arity(3, 3), ofVec(axisRotate(vec3(0), vec3(1), num(2)));
    if (f == "vturbulence") {
        unsupported(name.loc, "vturbulence()");
        return ofVec({0, 0, 0});
    }
    if (f == "str") return arity(3, 3), stringValue(formatNumber(num(0), num(1), num(2)), name.loc);
    if (f == "vstr") {
        arity(5, 5);
        int n = truncateTo<int>(num(0));
        const Value& v = args[1];
        std::string sep = str(2), out;
        for (int i = 0; i < n && i < 5; ++i) {
            double c = v.type == Value::Type::Float ? v.f : v.v[size_t(i)];
            out += (i ? sep : "") + formatNumber(c, num(3), num(4));
        }
        return stringValue(std::move(out), name.loc);
    }
    if (f == "concat") {
        std::string out;
        for (size_t i = 0; i < args.size(); ++i) out += str(i);
        return stringValue(std::move(out), name.loc);
    }
    if (f == "chr")
        return arity(1, 1), Value::ofString(std::string(1, char(truncateTo<int>(num(0)))));
    if (f == "asc") {
        arity(1, 1);
        std::string s = str(0);
        return Value::ofFloat(s.empty() ? 0 : double(static_cast<unsigned char>(s[0])));
    }
    if (f == "strlen") return arity(1, 1), Value::ofFloat(double(str(0).size()));
    if (f == "strupr" || f == "strlwr") {
        arity(1, 1);
        std::string s = str(0);
        for (char& c : s) c = char(f == "strupr" ? std::toupper(c) : std::tolower(c));
        return Value::ofString(s);
    }
    if (f == "substr") {
        arity(3, 3);
        std::string s = str(0);
        double start = num(1), len = num(2);
        if (start < 1 || len < 0 || start - 1 + len > double(s.size()))
            fail(name.loc, "substr() range is outside the string");
        return Value::ofString(s.substr(size_t(start - 1), size_t(len)));
    }
    if (f == "val") return arity(1, 1), Value::ofFloat(std::atof(str(0).c_str()));
    if (f == "strcmp") {
        arity(2, 2);
        int c = str(0).compare(str(1));
        return Value::ofFloat(c < 0 ? -1 : c > 0 ? 1 : 0);
    }
    if (f == "file_exists") {
        arity(1, 1);
        std::error_code ec;
        std::filesystem::path p = str(0);
        if (p.is_relative()) p = std::filesystem::path(path_).parent_path() / p;
        return Value::ofFloat(std::filesystem::exists(p, ec) ? 1 : 0);
    }
    fail(name.loc, "unknown function or undeclared identifier '" + f + "'");
}

}  // namespace glint::pov
