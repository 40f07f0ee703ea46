// SPDX-License-Identifier: Apache-2.0
// POV-Ray's `function { }`: its body read token by token, as POV-Ray's own function compiler
// reads it (directives and macros carried out between tokens, declared floats taken by value),
// and written out in the implicit shape's expression syntax (plugins/shapes/implicit/parser.h)
// fully parenthesised, so that POV-Ray's precedence holds whatever the implicit's is. Declared
// functions become the implicit's user functions; functions.inc's internal functions that
// scenes use most are written out from POV-Ray's definitions (source/core/.../fnintern.cpp).
// What Glint cannot evaluate (patterns, sum/prod, vector functions, the other internal functions)
// marks the function unsupported, and the isosurface that uses it is skipped with one warning.
#include "scene/pov/parser.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace glint::pov {

namespace {

std::string joined(const std::vector<std::string>& items) {
    std::string s;
    for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
    return s;
}

// functions.inc's internal functions Glint writes out: parameters x, y, z and then POV-Ray's
// extra ones, named a1, a2, ... in the bodies.
struct InternalFunction {
    int id;
    int params;
    const char* body;
};
constexpr InternalFunction kInternals[] = {
    // f_r
    {57, 3, "sqrt(a1*a1 + a2*a2 + a3*a3)"},
    // f_rounded_box(x, y, z, radius, sx, sy, sz): POV-Ray's own 1e-6 is kept, so that its
    // surface is where POV-Ray's is.
    {60, 7,
     "sqrt(max(0, abs(a1) - (a5 - a4))^2 + max(0, abs(a2) - (a6 - a4))^2 + "
     "max(0, abs(a3) - (a7 - a4))^2) - a4 - 0.000001"},
    // f_sphere(x, y, z, radius)
    {61, 4, "sqrt(a1*a1 + a2*a2 + a3*a3) - a4"},
    // f_superellipsoid(x, y, z, e, n)
    {68, 5,
     "1 - pow(pow(pow(abs(a1), 2/a4) + pow(abs(a2), 2/a4), a4/a5) + pow(abs(a3), 2/a5), "
     "a5*0.5)"},
    // f_th
    {69, 3, "atan2(a1, a3)"},
    // f_torus(x, y, z, major, minor), about y
    {70, 5, "sqrt((sqrt(a1*a1 + a3*a3) - a4)^2 + a2*a2) - a5"},
    // f_noise3d: the implicit's own, POV-Ray's noise with its default generator 2
    {76, 3, "f_noise3d(a1, a2, a3)"},
};

// POV-Ray's function built-ins the implicit syntax lacks, as user functions of it.
struct Helper {
    const char* name;
    int params;
    const char* body;
};
constexpr Helper kHelpers[] = {
    {"ceil", 1, "-floor(-a1)"},
    {"int", 1, "select(a1, -floor(-a1), floor(a1))"},
    {"atan", 1, "atan2(a1, 1)"},
    {"sinh", 1, "(exp(a1) - exp(-a1)) / 2"},
    {"cosh", 1, "(exp(a1) + exp(-a1)) / 2"},
    // Written so that neither end overflows to inf / inf.
    {"tanh", 1, "1 - 2 / (exp(2*a1) + 1)"},
    {"asinh", 1, "ln(a1 + sqrt(a1*a1 + 1))"},
    {"acosh", 1, "ln(a1 + sqrt(a1*a1 - 1))"},
    {"atanh", 1, "ln((1 + a1) / (1 - a1)) / 2"},
    {"degrees", 1, "a1 * 180 / pi"},
    {"radians", 1, "a1 * pi / 180"},
};

// The built-ins both syntaxes share, with their numbers of arguments.
struct Native {
    const char* name;
    int lo, hi;
};
constexpr Native kNative[] = {{"abs", 1, 1},   {"min", 2, 1000}, {"max", 2, 1000}, {"sqrt", 1, 1},
                              {"pow", 2, 2},   {"exp", 1, 1},    {"log", 1, 1},    {"ln", 1, 1},
                              {"sin", 1, 1},   {"cos", 1, 1},    {"tan", 1, 1},    {"asin", 1, 1},
                              {"acos", 1, 1},  {"atan2", 2, 2},  {"mod", 2, 2},    {"floor", 1, 1},
                              {"select", 3, 4}};

std::vector<std::string> paramNames(size_t n) {
    std::vector<std::string> p;
    for (size_t i = 1; i <= n; ++i) {
        // Appended, not "a" + to_string(i): GCC 12 warns falsely (-Wrestrict) on that form.
        std::string name = "a";
        name += std::to_string(i);
        p.push_back(std::move(name));
    }
    return p;
}

}  // namespace

std::string functionNumber(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return v < 0 ? cat("(", buf, ")") : std::string(buf);
}

std::string Function::declaration() const {
    return name + "(" + joined(params) + ") = " + body;
}

/// Reads one function body; a construct Glint cannot evaluate throws Unsupported, which
/// parseFunctionBody turns into the function's `unsupported`.
struct Parser::FunctionTranslator {
    struct Unsupported {
        FileLoc loc;
        std::string what;
    };

    Parser& p;
    // POV-Ray's parameter names and what they are in the implicit's text.
    const std::map<std::string, std::string>& names;
    Function& out;

    void call(const std::shared_ptr<const Function>& f, const FileLoc& loc) {
        // The hand-over orders callees before callers by a recursive walk.
        if (f->depth + 1 > kMaxFunctionDepth)
            p.fail(loc, "functions calling functions deeper than " +
                            std::to_string(kMaxFunctionDepth) + " (Glint's fixed limit)");
        out.depth = std::max(out.depth, f->depth + 1);
        for (const auto& c : out.calls)
            if (c == f) return;
        out.calls.push_back(f);
    }

    std::string conditional() {
        Nest nest(p);
        std::string c = orExpr();
        if (!p.peek().is("?")) return c;
        p.next();
        std::string a = conditional();
        p.expect(":");
        std::string b = conditional();
        // POV-Ray's c ? a : b takes a where c is not zero; -abs(c) < 0 exactly there.
        return "select(-abs(" + c + "), " + a + ", " + b + ")";
    }
    std::string orExpr() {
        std::string a = andExpr();
        while (p.accept("|")) a = cat("(", a, " | ", andExpr(), ")");
        return a;
    }
    std::string andExpr() {
        std::string a = comparison();
        while (p.accept("&")) a = cat("(", a, " & ", comparison(), ")");
        return a;
    }
    std::string comparison() {
        std::string a = sum();
        for (;;) {
            const Token& t = p.peek();
            if (t.kind != Token::Kind::Symbol) return a;
            std::string op = t.text;
            if (op != "<" && op != "<=" && op != "=" && op != "!=" && op != ">=" && op != ">")
                return a;
            p.next();
            a = cat("(", a, " ", op, " ", sum(), ")");
        }
    }
    std::string sum() {
        std::string a = product();
        while (p.peek().is("+") || p.peek().is("-")) {
            std::string op = p.next().text;
            a = cat("(", a, " ", op, " ", product(), ")");
        }
        return a;
    }
    std::string product() {
        std::string a = unary();
        while (p.peek().is("*") || p.peek().is("/")) {
            std::string op = p.next().text;
            a = cat("(", a, " ", op, " ", unary(), ")");
        }
        return a;
    }
    std::string unary() {
        const Token& t = p.peek();
        if (!t.is("-") && !t.is("+") && !t.is("!")) return primary();
        Nest nest(p);
        std::string op = p.next().text;
        if (op == "-") return "(-" + unary() + ")";
        if (op == "+") return unary();
        return "(" + unary() + " = 0)";
    }

    std::vector<std::string> arguments(const Token& name) {
        if (!p.peek().is("(")) p.fail(name.loc, "'" + name.text + "' needs its arguments in ( )");
        p.next();
        std::vector<std::string> args;
        if (!p.peek().is(")")) {
            args.push_back(conditional());
            while (p.accept(",")) args.push_back(conditional());
        }
        p.expect(")");
        return args;
    }
    void arity(const Token& name, const std::vector<std::string>& args, size_t n) {
        if (args.size() != n)
            p.fail(name.loc, "'" + name.text + "' takes " + std::to_string(n) + " arguments, not " +
                                 std::to_string(args.size()));
    }

    std::string primary() {
        const Token& t = p.peek();
        if (t.kind == Token::Kind::Number) return functionNumber(p.next().number);
        if (t.is("(")) {
            p.next();
            std::string r = conditional();
            p.expect(")");
            return "(" + r + ")";
        }
        if (t.is("<")) throw Unsupported{t.loc, "a vector-valued function"};
        if (t.kind != Token::Kind::Identifier) p.expected("a function expression");
        Token id = p.next();
        const std::string& w = id.text;
        if (auto it = names.find(w); it != names.end()) return it->second;
        if (w == "x" || w == "y" || w == "z" || w == "u" || w == "v")
            p.fail(id.loc, "'" + w + "' is not a parameter of this function");
        if (w == "pi") return "pi";
        if (w == "true" || w == "yes" || w == "on") return "1";
        if (w == "false" || w == "no" || w == "off") return "0";
        if (w == "clock") return functionNumber(p.options_.clock);
        for (const auto& [n, lo, hi] : kNative)
            if (w == n) {
                std::vector<std::string> args = arguments(id);
                if (args.size() < size_t(lo) || args.size() > size_t(hi))
                    p.fail(id.loc,
                           "'" + w + "' takes " +
                               (lo == hi ? std::to_string(lo)
                                         : std::to_string(lo) + " to " + std::to_string(hi)) +
                               " arguments, not " + std::to_string(args.size()));
                return w + "(" + joined(args) + ")";
            }
        for (const Helper& h : kHelpers)
            if (w == h.name) {
                std::vector<std::string> args = arguments(id);
                arity(id, args, size_t(h.params));
                std::shared_ptr<const Function> f = p.helperFunction(h.name, h.params, h.body);
                call(f, id.loc);
                return f->name + "(" + joined(args) + ")";
            }
        if (w == "sum" || w == "prod") throw Unsupported{id.loc, "'" + w + "'"};
        const Value* v = p.lookup(w);
        if (!v) p.fail(id.loc, "undeclared identifier '" + w + "' in a function");
        if (v->type == Value::Type::Float) {
            if (!std::isfinite(v->f)) p.fail(id.loc, "'" + w + "' is not finite");
            return functionNumber(v->f);
        }
        if (v->type == Value::Type::Vector || v->type == Value::Type::Colour) {
            // A component: V.x, C.red, ...
            Value copy = *v;
            if (!p.peek().is(".")) p.fail(id.loc, "a vector in a function needs a component (.x)");
            p.next();
            Token c = p.expectIdentifier("a component after '.'");
            static const std::pair<const char*, int> kComponents[] = {
                {"x", 0}, {"u", 0},    {"red", 0}, {"y", 1},      {"v", 1},       {"green", 1},
                {"z", 2}, {"blue", 2}, {"t", 3},   {"filter", 3}, {"transmit", 4}};
            for (const auto& [name, index] : kComponents)
                if (c.text == name && (index < copy.dims || copy.type == Value::Type::Colour))
                    return functionNumber(copy.v[size_t(index)]);
            p.fail(c.loc, "'" + w + "' has no component '" + c.text + "'");
        }
        if (v->type == Value::Type::Function) {
            std::shared_ptr<const Function> f = v->function;
            std::vector<std::string> args = arguments(id);
            arity(id, args, f->params.size());
            if (p.peek().is(".")) throw Unsupported{id.loc, "a vector-valued function"};
            if (!f->unsupported.empty()) throw Unsupported{f->unsupportedLoc, f->unsupported};
            call(f, id.loc);
            return f->name + "(" + joined(args) + ")";
        }
        if (v->type == Value::Type::Unsupported)
            throw Unsupported{id.loc, "'" + w + "' (" + v->s + ")"};
        p.fail(id.loc, "'" + w + "' is a " + std::string(typeName(v->type)) +
                           ", which a function cannot use");
    }
};

std::string Parser::uniqueFunctionName(const std::string& base) {
    // The implicit's own names are taken: functions.inc declares f_noise3d as internal(76),
    // whose translation calls the implicit's f_noise3d.
    int& n = functionNames_[base];
    if (n == 0 && base == "f_noise3d") n = 1;
    ++n;
    return n == 1 ? base : base + "_" + std::to_string(n);
}

std::shared_ptr<const Function> Parser::helperFunction(const std::string& name, int params,
                                                       const char* body) {
    auto& f = helpers_[name];
    if (!f) {
        auto h = std::make_shared<Function>();
        h->name = uniqueFunctionName("pov_" + name);
        h->params = paramNames(size_t(params));
        h->body = body;
        f = std::move(h);
    }
    return f;
}

void Parser::parseFunctionBody(const std::map<std::string, std::string>& names, Function* f) {
    FunctionTranslator tr{*this, names, *f};
    try {
        f->body = tr.conditional();
        if (!peek().is("}")) expected("an operator or '}' ending the function");
    } catch (const FunctionTranslator::Unsupported& u) {
        f->unsupported = u.what;
        f->unsupportedLoc = u.loc;
        f->calls.clear();
        // The rest of the body, whatever it holds: nothing in it was read as a block yet.
        for (int depth = 1;;) {
            const Token& t = peekRaw();
            if (t.kind == Token::Kind::End) expected("'}'");
            if (t.is("{")) ++depth;
            if (t.is("}") && --depth == 0) break;
            advance();
        }
    }
    expect("}");
}

std::shared_ptr<Function> Parser::parseFunctionDeclaration() {
    Token start = next();  // 'function'
    auto f = std::make_shared<Function>();
    f->loc = start.loc;
    std::map<std::string, std::string> names;
    if (accept("(")) {
        while (!peek().is(")")) {
            if (!f->params.empty()) expect(",");
            Token n = expectIdentifier("a parameter name");
            if (names.count(n.text)) fail(n.loc, "parameter '" + n.text + "' is given twice");
            std::string implicitName = "a";
            implicitName += std::to_string(f->params.size() + 1);
            names[n.text] = implicitName;
            f->params.push_back(implicitName);
        }
        expect(")");
    } else {
        // Without a parameter list POV-Ray's parameters are x, y, z (u and v naming x and y).
        f->params = paramNames(3);
        names = {{"x", "a1"}, {"y", "a2"}, {"z", "a3"}, {"u", "a1"}, {"v", "a2"}};
    }
    expect("{");
    if (peek().is("internal")) {
        Token in = next();
        expect("(");
        double id = parseFloat();
        expect(")");
        expect("}");
        f->internal = truncateTo<int>(id);
        for (const InternalFunction& k : kInternals)
            if (k.id == f->internal) {
                f->params = paramNames(size_t(k.params));
                f->body = k.body;
                return f;
            }
        f->unsupported = "internal(" + std::to_string(f->internal) + ")";
        f->unsupportedLoc = in.loc;
        return f;
    }
    const Token& k = peek();
    if (k.is("pattern") || k.is("pigment") || k.is("transform") || k.is("spline")) {
        f->unsupported = "a '" + k.text + "' function";
        f->unsupportedLoc = k.loc;
        for (int depth = 1;;) {
            const Token& t = peekRaw();
            if (t.kind == Token::Kind::End) expected("'}'");
            if (t.is("{")) ++depth;
            if (t.is("}") && --depth == 0) break;
            advance();
        }
        expect("}");
        return f;
    }
    parseFunctionBody(names, f.get());
    return f;
}

void Parser::nameFunction(Function* f, const std::string& declared) {
    f->name = uniqueFunctionName(declared);
    if (f->internal >= 0 && !f->unsupported.empty())
        f->unsupported =
            "'" + declared + "' (functions.inc's internal(" + std::to_string(f->internal) + "))";
}

std::vector<std::string> Parser::functionDeclarations(const Function& f) {
    std::vector<std::string> out;
    std::set<const Function*> seen;
    // Callees before callers: the implicit's user functions may call only earlier ones.
    auto visit = [&](auto&& self, const Function& g) -> void {
        for (const auto& c : g.calls) {
            if (!seen.insert(c.get()).second) continue;
            self(self, *c);
            out.push_back(c->declaration());
        }
    };
    visit(visit, f);
    return out;
}

}  // namespace glint::pov
