// SPDX-License-Identifier: Apache-2.0
// POV-Ray's expressions: floats, vectors (2 to 5 components), colours (r, g, b, filter,
// transmit) and strings, with POV-Ray's precedence (?:, |, &, comparisons, + -, * /, unary) and
// built-in functions. Inside a vector literal '>' closes the vector, so a comparison there needs
// parentheses, as in POV-Ray.
#include "scene/pov/parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace glint::pov {

namespace {

constexpr double kPovPi = 3.1415926535897932384626;

bool isComponentWord(const Token& t) {
    return t.is("red") || t.is("green") || t.is("blue") || t.is("filter") || t.is("transmit") ||
           t.is("gray") || t.is("grey");
}

bool isRgbWord(const Token& t) {
    return t.is("rgb") || t.is("rgbf") || t.is("rgbt") || t.is("rgbft") || t.is("srgb") ||
           t.is("srgbf") || t.is("srgbt") || t.is("srgbft");
}

}  // namespace

const char* typeName(Value::Type type) {
    switch (type) {
        case Value::Type::Float:
            return "float";
        case Value::Type::Vector:
            return "vector";
        case Value::Type::Colour:
            return "colour";
        case Value::Type::String:
            return "string";
        case Value::Type::Array:
            return "array";
        case Value::Type::Object:
            return "object";
        case Value::Type::Texture:
            return "texture";
        case Value::Type::Pigment:
            return "pigment";
        case Value::Type::Finish:
            return "finish";
        case Value::Type::Interior:
            return "interior";
        case Value::Type::Transform:
            return "transform";
        case Value::Type::Camera:
            return "camera";
        case Value::Type::Light:
            return "light_source";
        case Value::Type::ColourMap:
            return "color_map";
        case Value::Type::Macro:
            return "macro";
        case Value::Type::Normal:
            return "normal";
        case Value::Type::RandomStream:
            return "random stream";
        case Value::Type::Material:
            return "material";
        case Value::Type::Function:
            return "function";
        case Value::Type::SkySphere:
            return "sky_sphere";
        case Value::Type::Unsupported:
            return "unsupported item";
    }
    return "value";
}

// ---- typed entry points ------------------------------------------------------------------------

Value Parser::parseExpression() {
    return parseConditional(false);
}

double Parser::parseFloat() {
    FileLoc loc = peek().loc;
    Value v = parseExpression();
    if (v.type == Value::Type::Float) return v.f;
    // POV-Ray reads a vector where a float is wanted as its first component.
    if (v.type == Value::Type::Vector || v.type == Value::Type::Colour) return v.v[0];
    fail(loc, std::string("expected a float, found a ") + typeName(v.type));
}

bool Parser::startsFloat() {
    const Token& t = peek();
    if (t.kind == Token::Kind::Number || t.is("(") || t.is("-") || t.is("+")) return true;
    if (t.kind != Token::Kind::Identifier) return false;
    if (t.is("on") || t.is("off") || t.is("true") || t.is("false") || t.is("yes") || t.is("no"))
        return true;
    const Value* v = lookup(t.text);
    return v && v->type == Value::Type::Float;
}

std::array<double, 5> Parser::parseVectorN(int dims) {
    FileLoc loc = peek().loc;
    Value v = parseExpression();
    if (v.type == Value::Type::Float) return {v.f, v.f, v.f, v.f, v.f};
    if (v.type == Value::Type::Vector || v.type == Value::Type::Colour) {
        // POV-Ray promotes a shorter vector with zeros: translate <1, 2> moves in x and y.
        if (v.dims < 2 && v.type == Value::Type::Vector)
            fail(loc, "expected a vector of " + std::to_string(dims) + " components, found " +
                          std::to_string(v.dims));
        return v.v;
    }
    fail(loc, std::string("expected a vector, found a ") + typeName(v.type));
}

Vec3d Parser::parseVector3() {
    std::array<double, 5> v = parseVectorN(3);
    return {v[0], v[1], v[2]};
}

Colour5 Parser::parseColour() {
    FileLoc loc = peek().loc;
    // A colour expression may be followed by component keywords: "Orange*0.8 filter 0.6".
    Token start = peek();
    if (start.is("color") || start.is("colour")) next();
    Value v = parseColourKeyword(start);
    switch (v.type) {
        case Value::Type::Float:
            return {v.f, v.f, v.f, v.f, v.f};
        case Value::Type::Vector:
            return {v.v[0], v.v[1], v.dims > 2 ? v.v[2] : 0, v.dims > 3 ? v.v[3] : 0,
                    v.dims > 4 ? v.v[4] : 0};
        case Value::Type::Colour:
            return v.colour();
        default:
            fail(loc, std::string("expected a colour, found a ") + typeName(v.type));
    }
}

std::string Parser::parseString() {
    FileLoc loc = peek().loc;
    Value v = parseExpression();
    if (v.type != Value::Type::String)
        fail(loc, std::string("expected a string, found a ") + typeName(v.type));
    return v.s;
}

// ---- operators ---------------------------------------------------------------------------------

namespace {

// Float op float, or componentwise with floats promoted; a colour wins over a vector.
template <typename Op>
Value combine(const Value& a, const Value& b, Op op) {
    if (a.type == Value::Type::Float && b.type == Value::Type::Float)
        return Value::ofFloat(op(a.f, b.f));
    Value r;
    r.type = (a.type == Value::Type::Colour || b.type == Value::Type::Colour) ? Value::Type::Colour
                                                                              : Value::Type::Vector;
    r.dims = r.type == Value::Type::Colour ? 5 : std::max(a.dims, b.dims);
    for (int i = 0; i < 5; ++i) {
        double x = a.type == Value::Type::Float ? a.f : a.v[i];
        double y = b.type == Value::Type::Float ? b.f : b.v[i];
        r.v[i] = op(x, y);
    }
    return r;
}

}  // namespace

Value Parser::parseConditional(bool inVector) {
    Nest nest(*this);
    Value c = parseOr(inVector);
    if (!peekRaw().is("?")) return c;
    FileLoc loc = next().loc;
    if (c.type != Value::Type::Float) fail(loc, "the condition of '?' must be a float");
    Value a = parseConditional(inVector);
    expect(":");
    Value b = parseConditional(inVector);
    return c.f != 0 ? a : b;
}

Value Parser::parseOr(bool inVector) {
    Value a = parseAnd(inVector);
    while (peekRaw().is("|")) {
        FileLoc loc = next().loc;
        Value b = parseAnd(inVector);
        if (a.type != Value::Type::Float || b.type != Value::Type::Float)
            fail(loc, "'|' needs floats");
        a = Value::ofFloat((a.f != 0 || b.f != 0) ? 1 : 0);
    }
    return a;
}

Value Parser::parseAnd(bool inVector) {
    Value a = parseComparison(inVector);
    while (peekRaw().is("&")) {
        FileLoc loc = next().loc;
        Value b = parseComparison(inVector);
        if (a.type != Value::Type::Float || b.type != Value::Type::Float)
            fail(loc, "'&' needs floats");
        a = Value::ofFloat((a.f != 0 && b.f != 0) ? 1 : 0);
    }
    return a;
}

Value Parser::parseComparison(bool inVector) {
    Value a = parseSum(inVector);
    for (;;) {
        const Token& t = peekRaw();
        // A vector followed by '<' is the next vector (box { <a> <b> }), not a comparison.
        bool op = t.kind == Token::Kind::Symbol && a.type != Value::Type::Vector &&
                  a.type != Value::Type::Colour &&
                  (t.text == "<" || t.text == "<=" || t.text == "=" || t.text == "!=" ||
                   t.text == ">=" || (t.text == ">" && !inVector));
        if (!op) return a;
        Token o = next();
        Value b = parseSum(inVector);
        if (a.type == Value::Type::String && b.type == Value::Type::String &&
            (o.text == "=" || o.text == "!=")) {
            a = Value::ofFloat((a.s == b.s) == (o.text == "=") ? 1 : 0);
            continue;
        }
        if (!a.isNumeric() || !b.isNumeric()) fail(o.loc, "'" + o.text + "' needs numbers");
        double x = a.type == Value::Type::Float ? a.f : a.v[0];
        double y = b.type == Value::Type::Float ? b.f : b.v[0];
        bool r = o.text == "<"    ? x < y
                 : o.text == "<=" ? x <= y
                 : o.text == "="  ? x == y
                 : o.text == "!=" ? x != y
                 : o.text == ">=" ? x >= y
                                  : x > y;
        a = Value::ofFloat(r ? 1 : 0);
    }
}

Value Parser::parseSum(bool inVector) {
    Value a = parseProduct(inVector);
    for (;;) {
        const Token& t = peekRaw();
        if (!t.is("+") && !t.is("-")) return a;
        Token o = next();
        Value b = parseProduct(inVector);
        if (!a.isNumeric() || !b.isNumeric()) fail(o.loc, "'" + o.text + "' needs numbers");
        a = o.text == "+" ? combine(a, b, [](double x, double y) { return x + y; })
                          : combine(a, b, [](double x, double y) { return x - y; });
    }
}

Value Parser::parseProduct(bool inVector) {
    Value a = parseUnary(inVector);
    for (;;) {
        const Token& t = peekRaw();
        if (!t.is("*") && !t.is("/")) return a;
        Token o = next();
        Value b = parseUnary(inVector);
        if (!a.isNumeric() || !b.isNumeric()) fail(o.loc, "'" + o.text + "' needs numbers");
        // POV-Ray divides by zero without complaint and warns; a huge value keeps images finite.
        a = o.text == "*" ? combine(a, b, [](double x, double y) { return x * y; })
                          : combine(a, b, [](double x, double y) {
                                return y == 0 ? (x == 0 ? 0 : std::copysign(1e300, x)) : x / y;
                            });
    }
}

Value Parser::parseUnary(bool inVector) {
    const Token& t = peek();
    if (t.is("-") || t.is("+") || t.is("!")) {
        Nest nest(*this);
        Token o = next();
        Value v = parseUnary(inVector);
        if (!v.isNumeric()) fail(o.loc, "'" + o.text + "' needs a number");
        if (o.text == "-")
            return combine(Value::ofFloat(0), v, [](double, double y) { return -y; });
        if (o.text == "!") {
            if (v.type != Value::Type::Float) fail(o.loc, "'!' needs a float");
            return Value::ofFloat(v.f == 0 ? 1 : 0);
        }
        return v;
    }
    return parsePostfix(inVector);
}

Value Parser::parsePostfix(bool inVector) {
    Value v = parsePrimary(inVector);
    while (peekRaw().is(".")) {
        Token dot = next();
        Token c = expectIdentifier("a component (x, y, z, t, red, green, blue, filter, transmit)");
        if (v.type != Value::Type::Vector && v.type != Value::Type::Colour)
            fail(dot.loc, std::string("'.") + c.text + "' needs a vector or colour, not a " +
                              typeName(v.type));
        int i = (c.is("x") || c.is("u") || c.is("red"))     ? 0
                : (c.is("y") || c.is("v") || c.is("green")) ? 1
                : (c.is("z") || c.is("blue"))               ? 2
                : (c.is("t") || c.is("filter"))             ? 3
                : c.is("transmit")                          ? 4
                                                            : -1;
        if (c.is("gray") || c.is("grey")) {
            v = Value::ofFloat(0.297 * v.v[0] + 0.589 * v.v[1] + 0.114 * v.v[2]);
            continue;
        }
        if (i < 0) fail(c.loc, "unknown component '." + c.text + "'");
        if (v.type == Value::Type::Vector && i >= v.dims)
            fail(c.loc, "'." + c.text + "' of a " + std::to_string(v.dims) + "-component vector");
        v = Value::ofFloat(v.v[i]);
    }
    return v;
}

std::vector<int> Parser::parseIndices(const Array& array, const Token& name) {
    std::vector<int> indices;
    while (peekRaw().is("[")) {
        Token open = next();
        double i = parseFloat();
        expect("]");
        size_t dim = indices.size();
        if (dim >= array.sizes.size())
            fail(open.loc, "'" + name.text + "' has only " + std::to_string(array.sizes.size()) +
                               " dimension(s)");
        int k = truncateTo<int>(std::floor(i));
        if (!(i >= 0) || k >= array.sizes[dim])
            fail(open.loc, "index " + formatNumber(i, 0, std::floor(i) == i ? 0 : 3) +
                               " is out of range for '" + name.text + "' (size " +
                               std::to_string(array.sizes[dim]) + ")");
        indices.push_back(k);
    }
    if (indices.size() != array.sizes.size())
        fail(name.loc,
             "'" + name.text + "' needs " + std::to_string(array.sizes.size()) + " index(es)");
    return indices;
}

Value Parser::parseVectorLiteral() {
    Token open = next();
    std::array<double, 5> v{};
    int n = 0;
    for (;;) {
        if (n == 5) fail(open.loc, "a vector has at most 5 components");
        FileLoc loc = peek().loc;
        Value c = parseConditional(true);
        if (c.type != Value::Type::Float)
            fail(loc,
                 std::string("a vector's component must be a float, found a ") + typeName(c.type));
        v[size_t(n++)] = c.f;
        if (accept(",")) continue;
        // POV-Ray also reads components separated by spaces only: "< -1 0 0 >".
        const Token& t = peek();
        if (t.kind == Token::Kind::Number || t.kind == Token::Kind::Identifier || t.is("("))
            continue;
        break;
    }
    expect(">");
    if (n < 2) fail(open.loc, "a vector needs at least 2 components");
    return Value::ofVector(v, n);
}

Value Parser::parseColourKeyword(const Token& t) {
    Colour5 c;
    bool any = false;
    for (;;) {
        const Token& k = peek();
        // An rgb word starts a colour: after one is read, it is the next colour's (a block
        // pattern's second, "checker rgb 0.8 rgb <0.3, 0.2, 0.1>"), as POV-Ray reads it.
        if (isRgbWord(k) && any) break;
        if (isRgbWord(k)) {
            Token w = next();
            std::array<double, 5> v = parseVectorN(3);
            bool isSrgb = w.text[0] == 's';
            std::string kind = isSrgb ? w.text.substr(1) : w.text;
            auto decode = [&](double x) {
                if (!isSrgb) return x;
                return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
            };
            c.r = decode(v[0]);
            c.g = decode(v[1]);
            c.b = decode(v[2]);
            if (kind == "rgbf") c.filter = v[3];
            if (kind == "rgbt") c.transmit = v[3];
            if (kind == "rgbft") c.filter = v[3], c.transmit = v[4];
            any = true;
        } else if (isComponentWord(k)) {
            Token w = next();
            double f = parseFloat();
            if (w.is("red")) c.r = f;
            if (w.is("green")) c.g = f;
            if (w.is("blue")) c.b = f;
            if (w.is("filter")) c.filter = f;
            if (w.is("transmit")) c.transmit = f;
            if (w.is("gray") || w.is("grey")) c.r = c.g = c.b = f;
            any = true;
        } else if (!any && !k.is("}")) {
            FileLoc loc = k.loc;
            Value v = parseSum(false);
            if (v.type == Value::Type::Float)
                c = {v.f, v.f, v.f, v.f, v.f};
            else if (v.type == Value::Type::Vector)
                c = {v.v[0], v.v[1], v.dims > 2 ? v.v[2] : 0, v.dims > 3 ? v.v[3] : 0,
                     v.dims > 4 ? v.v[4] : 0};
            else if (v.type == Value::Type::Colour)
                c = v.colour();
            else
                fail(loc, std::string("expected a colour, found a ") + typeName(v.type));
            any = true;
        } else {
            break;
        }
    }
    if (!any) fail(t.loc, "'" + t.text + "' needs a colour");
    return Value::ofColour(c);
}

Value Parser::parsePrimary(bool inVector) {
    const Token& t = peek();
    switch (t.kind) {
        case Token::Kind::Number:
            return Value::ofFloat(next().number);
        case Token::Kind::String:
            return Value::ofString(next().text);
        case Token::Kind::End:
        case Token::Kind::Directive:
            expected("an expression");
        case Token::Kind::Symbol:
            if (t.is("(")) {
                next();
                Value v = parseConditional(false);
                expect(")");
                return v;
            }
            if (t.is("<")) return parseVectorLiteral();
            expected("an expression");
        case Token::Kind::Identifier:
            break;
    }
    Token id = next();
    const std::string& w = id.text;
    auto vec = [](double a, double b, double c) { return Value::ofVector({a, b, c, 0, 0}, 3); };
    if (w == "x") return vec(1, 0, 0);
    if (w == "y") return vec(0, 1, 0);
    if (w == "z") return vec(0, 0, 1);
    if (w == "t") return Value::ofVector({0, 0, 0, 1, 0}, 4);
    if (w == "u") return Value::ofVector({1, 0, 0, 0, 0}, 2);
    if (w == "v") return Value::ofVector({0, 1, 0, 0, 0}, 2);
    if (w == "pi") return Value::ofFloat(kPovPi);
    if (w == "tau") return Value::ofFloat(2 * kPovPi);
    if (w == "true" || w == "yes" || w == "on") return Value::ofFloat(1);
    if (w == "false" || w == "no" || w == "off") return Value::ofFloat(0);
    if (w == "clock") return Value::ofFloat(options_.clock);
    if (w == "clock_delta") return Value::ofFloat(1);
    if (w == "clock_on" || w == "frame_number" || w == "initial_frame" || w == "final_frame" ||
        w == "initial_clock")
        return Value::ofFloat(0);
    if (w == "final_clock") return Value::ofFloat(1);
    if (w == "image_width") return Value::ofFloat(options_.imageWidth);
    if (w == "image_height") return Value::ofFloat(options_.imageHeight);
    if (w == "version") return Value::ofFloat(version_);
    if (w == "color" || w == "colour") return parseColourKeyword(id);
    if (isRgbWord(id)) {
        --frames_.back().pos;  // parseColourKeyword reads the rgb word itself
        return parseColourKeyword(id);
    }
    if (peekRaw().is("(")) {
        if (const Value* v = lookup(w); !v) return parseFunction(id);
    }
    const Value* v = lookup(w);
    if (!v) fail(id.loc, "undeclared identifier '" + w + "'");
    if (v->type == Value::Type::Unsupported)
        fail(id.loc, "'" + w + "' holds " + v->s + ", which Glint does not support");
    if (v->type == Value::Type::Function)
        fail(id.loc, "'" + w + "' is a function: Glint evaluates functions only in isosurfaces");
    if (v->type == Value::Type::Array && peekRaw().is("[")) {
        std::shared_ptr<Array> array = v->array;
        const std::optional<Value>& e = array->at(parseIndices(*array, id));
        if (!e) fail(id.loc, "this element of '" + w + "' was never assigned");
        return *e;
    }
    (void)inVector;
    return *v;
}

}  // namespace glint::pov
