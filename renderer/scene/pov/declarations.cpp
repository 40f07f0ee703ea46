// SPDX-License-Identifier: Apache-2.0
// #declare and #local, and the values they (and macro arguments) accept: expressions, and the
// scene items POV-Ray lets an identifier name (objects, textures, finishes, arrays, functions).
#include "scene/pov/parser.h"

#include <glint/memory.h>

#include <cmath>
#include <functional>
#include <set>

namespace glint::pov {

Value Parser::parseAnyValue(bool* needsSemicolon) {
    Nest nest(*this);
    const Token& k = peek();
    Value value;
    if (isObjectKeyword(k)) {
        value.type = Value::Type::Object;
        if (k.is("light_source")) {
            value.type = Value::Type::Light;
            Token lt = next();
            value.light = std::make_shared<Light>(parseLight(nullptr));
        } else {
            value.object = std::make_shared<Object>(parseObject());
        }
    } else if (k.is("texture")) {
        Token start = next();
        expect("{");
        Texture tex = defaultTexture_;
        parseTextureItems(tex, start);
        // Layered textures: later layers lie on top.
        while (peekRaw().is("texture")) {
            Token layer = next();
            expect("{");
            Texture top = defaultTexture_;
            parseTextureItems(top, layer);
            tex = layerOver(std::move(top), tex, layer.loc);
        }
        value.type = Value::Type::Texture;
        value.texture = std::make_shared<Texture>(std::move(tex));
    } else if (k.is("material")) {
        next();
        Object holder;
        parseMaterial(holder);
        value.type = Value::Type::Material;
        value.texture = holder.texture;
        value.interior = holder.interior;
    } else if (k.is("sky_sphere")) {
        next();
        value.type = Value::Type::SkySphere;
        if (std::optional<Pigment> sky = parseSkySphere())
            value.pigment = std::make_shared<Pigment>(std::move(*sky));
    } else if (k.is("fog") || k.is("media") || k.is("rainbow") || k.is("density") ||
               k.is("photons") || k.is("radiosity")) {
        Token w = next();
        unsupported(w.loc, "'" + w.text + "'");
        skipBlock();
        value.type = Value::Type::Unsupported;
        value.s = "a " + w.text;
        return value;
    } else if (k.is("pigment")) {
        next();
        value.type = Value::Type::Pigment;
        value.pigment = std::make_shared<Pigment>(parsePigment(nullptr));
    } else if (k.is("finish")) {
        next();
        value.type = Value::Type::Finish;
        value.finish = std::make_shared<Finish>(parseFinish(nullptr));
    } else if (k.is("interior")) {
        next();
        value.type = Value::Type::Interior;
        value.interior = std::make_shared<Interior>(parseInterior(nullptr));
    } else if (k.is("normal")) {
        next();
        value.type = Value::Type::Normal;
        value.normal = std::make_shared<Normal>(parseNormal(nullptr));
    } else if (k.is("color_map") || k.is("colour_map")) {
        next();
        value.type = Value::Type::ColourMap;
        value.colourMap = std::make_shared<std::vector<MapEntry>>(parseColourMap());
    } else if (k.is("transform")) {
        next();
        value.type = Value::Type::Transform;
        value.transform = std::make_shared<Transform>(parseTransformBlock());
    } else if (k.is("camera")) {
        next();
        value.type = Value::Type::Camera;
        value.camera = std::make_shared<Camera>(parseCamera(nullptr));
    } else if (k.is("array")) {
        Token a = next();
        auto arr = std::make_shared<Array>();
        // peekRaw: a directive after the declaration must not run before it is defined.
        while (peekRaw().is("[")) {
            if (arr->sizes.size() == kMaxArrayDimensions)
                fail(peekRaw().loc, "an array has at most " + std::to_string(kMaxArrayDimensions) +
                                        " dimensions (POV-Ray's limit)");
            next();
            double n = parseFloat();
            if (!(n >= 1 && n <= 1e8 && n == std::floor(n)))
                fail(a.loc, "an array dimension must be a whole number of at least 1");
            arr->sizes.push_back(int(n));
            expect("]");
        }
        if (arr->sizes.empty()) expected("'[' and the array's size");
        uint64_t count = 1;
        for (int s : arr->sizes) {
            count *= uint64_t(s);
            if (count > options_.limits.array)
                overLimit(a.loc, "an array of " + std::to_string(count) + " or more elements",
                          "array", options_.limits.array);
        }
        const std::string refused =
            memoryBudgetExceeded(bytesFor(count, sizeof(std::optional<Value>)),
                                 "an array of " + std::to_string(count) + " elements");
        if (!refused.empty()) fail(a.loc, refused);
        countTokens(count, a.loc);
        arr->elements.resize(count);
        if (peekRaw().is("{")) {
            next();
            // Nested initialisers, row-major; each level is a brace list.
            size_t filled = 0;
            std::function<void(size_t)> fill = [&](size_t dim) {
                for (int i = 0; i < arr->sizes[dim]; ++i) {
                    if (i > 0) expect(",");
                    if (dim + 1 < arr->sizes.size()) {
                        expect("{");
                        fill(dim + 1);
                        expect("}");
                    } else {
                        bool unused = false;
                        arr->elements[filled++] = parseAnyValue(&unused);
                    }
                }
                accept(",");
            };
            fill(0);
            expect("}");
        }
        value.type = Value::Type::Array;
        value.array = std::move(arr);
    } else if (k.is("function")) {
        // Read now and judged where it is used: functions.inc declares dozens that Glint
        // cannot evaluate and few scenes call.
        std::shared_ptr<Function> f = parseFunctionDeclaration();
        nameFunction(f.get(), "function");
        value.type = Value::Type::Function;
        value.function = std::move(f);
        return value;
    } else if (k.is("spline")) {
        unsupported(k.loc, "'" + k.text + "' declarations");
        value.s = "a " + k.text;
        next();
        if (peek().is("(")) skipParens();
        skipBlock();
        value.type = Value::Type::Unsupported;
        return value;
    } else {
        value = parseExpression();
        // Arrays are values: the copy is the declared identifier's own.
        if (value.type == Value::Type::Array) {
            countTokens(value.array->elements.size(), k.loc);
            value.array = std::make_shared<Array>(*value.array);
        }
        // POV-Ray 3.5+ wants ';' after floats, vectors and colours (strings are exempt).
        *needsSemicolon = value.isNumeric();
    }
    return value;
}

void Parser::declareDirective(const Token& t, bool local) {
    Token name = expectIdentifier("an identifier to declare");
    if (name.is("deprecated")) {
        // #declare deprecated [once] "message" Name = ...: a warning when the name is used.
        accept("once");
        parseString();
        name = expectIdentifier("an identifier to declare");
    }
    static const std::set<std::string> kReserved = {"x", "y", "z", "t", "u", "v", "pi"};
    if (kReserved.count(name.text) || isObjectKeyword(name))
        fail(name.loc, "'" + name.text + "' is a reserved word and cannot be declared");
    std::shared_ptr<Array> array;
    std::vector<int> indices;
    if (peekRaw().is("[")) {
        const Value* a = lookup(name.text);
        if (!a || a->type != Value::Type::Array)
            fail(name.loc, "'" + name.text + "' is not an array");
        array = a->array;
        indices = parseIndices(*array, name);
    }
    expect("=");
    // A macro's parameter passed an identifier is a reference to it (POV-Ray 3.7).
    std::vector<std::pair<std::string, size_t>> targets;
    if (!local && !array) targets = parameterTargets(name.text);
    bool needsSemicolon = false;
    Value value = parseAnyValue(&needsSemicolon);
    // An unsupported declaration is still declared: using it names what it was.
    // Read without carrying out directives: a following #ifdef must see this declaration.
    bool semicolon = peekRaw().is(";");
    if (semicolon) advance();
    if (needsSemicolon && !semicolon && version_ >= 3.5)
        fail(peekRaw().loc, "expected ';' after the declaration of " + name.text +
                                " (POV-Ray 3.5 and later require it)");
    if (value.type == Value::Type::Function) {
        auto f = std::make_shared<Function>(*value.function);
        nameFunction(f.get(), name.text);
        value.function = std::move(f);
    }
    if (array) {
        array->at(indices) = std::move(value);
        return;
    }
    (void)t;
    if (!targets.empty()) {
        for (const auto& [target, scope] : targets)
            if (scope < scopes_.size()) scopes_[scope][target] = value;
        return;
    }
    define(name.text, std::move(value), local);
}

}  // namespace glint::pov
