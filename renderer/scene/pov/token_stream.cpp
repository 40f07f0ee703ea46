// SPDX-License-Identifier: Apache-2.0
// The token stream: files and #include, macro calls, and the directives that decide which tokens
// the parser sees (#if, #while, #for, #switch, #macro), and the messages (#declare's values:
// declarations.cpp).
// Control directives are kept on a stack of open blocks; a loop jumps back by moving the read
// position in its file's token list.
#include "scene/pov/parser.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace glint::pov {

namespace {

bool opensBlock(const Token& t) {
    return t.kind == Token::Kind::Directive &&
           (t.text == "if" || t.text == "ifdef" || t.text == "ifndef" || t.text == "while" ||
            t.text == "for" || t.text == "switch" || t.text == "macro");
}

// Debian's povray-includes package.
constexpr const char* kPovRayIncludeDir = "/usr/share/povray-3.7/include";

}  // namespace

Parser::Parser(const std::string& path, SceneBuilder& builder, Options options)
    : path_(path), builder_(builder), options_(std::move(options)) {
    scopes_.emplace_back();
}

// ---- limits ------------------------------------------------------------------------------------

Parser::Nest::Nest(Parser& p) : p_(p) {
    // Counted before the check, so that the destructor's decrement always matches.
    if (++p_.nesting_ > kMaxNesting)
        p_.fail(p_.peekRaw().loc, "nested deeper than " + std::to_string(kMaxNesting) +
                                      " levels (parentheses, operators, objects, textures, "
                                      "directives and macro arguments together; Glint's fixed "
                                      "limit)");
}

void Parser::overLimit(const FileLoc& loc, const std::string& what, const char* name,
                       uint64_t limit) const {
    fail(loc, what + ": more than the limit of " + std::to_string(limit) + " (--pov-limit " + name +
                  "=N raises it)");
}

void Parser::tokensOverLimit(const FileLoc& loc) const {
    overLimit(loc, "the scene reads tokens (loops and macros counted at every pass)", "tokens",
              options_.limits.tokens);
}

void Parser::countObjects(uint64_t n, const FileLoc& loc) {
    objectsMade_ += n;
    if (objectsMade_ > options_.limits.objects)
        overLimit(loc, "the scene makes objects (copies counted node by node)", "objects",
                  options_.limits.objects);
}

Value Parser::stringValue(std::string s, const FileLoc& loc) const {
    if (s.size() > options_.limits.string)
        overLimit(loc, "a string of " + std::to_string(s.size()) + " characters", "string",
                  options_.limits.string);
    return Value::ofString(std::move(s));
}

void Parser::adopt(Object& parent, Object child, const FileLoc& loc) const {
    if (child.height + 1 > kMaxObjectHeight)
        fail(loc, "objects nested deeper than " + std::to_string(kMaxObjectHeight) +
                      " (CSG inside CSG, declared objects included; Glint's fixed limit)");
    parent.nodes += child.nodes;
    parent.height = std::max(parent.height, child.height + 1);
    parent.children.push_back(std::move(child));
}

// ---- reading tokens ----------------------------------------------------------------------------

const Token& Parser::peekRaw() {
    for (;;) {
        Frame& f = frames_.back();
        if (f.pos < f.end) return (*f.tokens)[f.pos];
        // A macro's body flows on into its caller's tokens ("M(1) + 2"); a file's end is a token
        // of its own, left only by peek(), so that lookahead at the end of an included file
        // never leaves it behind while a directive there is still being read.
        if (f.kind == Frame::Kind::File) return (*f.tokens)[f.end];
        popFrame();
    }
}

const Token& Parser::peek() {
    for (;;) {
        const Token& t = peekRaw();
        if (t.kind == Token::Kind::End && frames_.size() > 1) {
            popFrame();
            continue;
        }
        if (t.kind == Token::Kind::Directive) {
            Token d = t;
            advance();
            // A directive read while another's head is being read (#declare #declare ...) is a
            // level deeper: a loop that reopens one each pass would otherwise recurse once per
            // pass until the stack ran out. One at the top is no level, as before.
            struct Depth {
                int& depth;
                ~Depth() { --depth; }
            } depth{++directiveDepth_};
            std::optional<Nest> nest;
            if (directiveDepth_ > 1) nest.emplace(*this);
            directive(d);
            continue;
        }
        if (t.kind == Token::Kind::Identifier) {
            const Value* v = lookup(t.text);
            if (v && v->type == Value::Type::Macro && v->macro) {
                Token name = t;
                std::shared_ptr<const Macro> macro = v->macro;
                advance();
                callMacro(name, *macro);
                continue;
            }
        }
        return t;
    }
}

Token Parser::next() {
    Token t = peek();
    if (t.kind != Token::Kind::End) advance();
    return t;
}

bool Parser::accept(const char* symbol) {
    if (!peek().is(symbol)) return false;
    next();
    return true;
}

void Parser::expect(const char* symbol) {
    if (!accept(symbol)) expected(std::string("'") + symbol + "'");
}

Token Parser::expectIdentifier(const char* what) {
    if (peek().kind != Token::Kind::Identifier) expected(what);
    return next();
}

void Parser::fail(const FileLoc& loc, const std::string& message) const {
    std::string chain;
    for (size_t i = frames_.size(); i-- > 1;) {
        const Frame& f = frames_[i];
        chain += (chain.empty() ? " (" : ", ") +
                 std::string(f.kind == Frame::Kind::File ? "included from "
                                                         : "in macro " + f.name + " called from ") +
                 f.from.toString();
    }
    if (!chain.empty()) chain += ")";
    throwError(loc, message + chain);
}

void Parser::expected(const std::string& what) {
    const Token& t = peekRaw();
    fail(t.loc, "expected " + what + ", found " + describe(t));
}

void Parser::warnOnce(const FileLoc& loc, const std::string& feature) {
    if (warned_.insert({loc.file, feature}).second) builder_.warn(loc, feature);
}

void Parser::unsupported(const FileLoc& loc, const std::string& feature) {
    if (options_.strict) fail(loc, feature + " is not supported (--strict)");
    warnOnce(loc, feature + " is not supported; ignored");
}

// ---- files and macros --------------------------------------------------------------------------

void Parser::pushFile(const std::string& path, const FileLoc& from) {
    for (const Frame& f : frames_)
        if (f.kind == Frame::Kind::File && f.name == path)
            fail(from, "#include loop: '" + path + "' is already being read");
    if (frames_.size() >= kMaxIncludeDepth)
        fail(from, "#include nested deeper than " + std::to_string(kMaxIncludeDepth) +
                       " files (Glint's fixed limit)");
    Frame f;
    std::shared_ptr<const TokenList>& tokens = fileTokens_[path];
    if (!tokens) tokens = tokenizeFile(path, from);
    f.tokens = tokens;
    f.end = f.tokens->size() - 1;
    f.kind = Frame::Kind::File;
    f.from = from;
    f.name = path;
    f.scopes = scopes_.size();
    f.controls = controls_.size();
    // An include file has its own #local scope; the main file's #local is #declare.
    if (!frames_.empty()) scopes_.emplace_back();
    frames_.push_back(std::move(f));
}

void Parser::popFrame() {
    const Frame& f = frames_.back();
    if (controls_.size() > f.controls) {
        const Control& c = controls_.back();
        fail(c.loc, std::string("this block has no #end before the end of ") +
                        (f.kind == Frame::Kind::File ? "the file" : "macro " + f.name));
    }
    scopes_.resize(f.scopes ? f.scopes : 1);
    frames_.pop_back();
}

void Parser::includeDirective(const Token& t) {
    std::string name = parseString();
    pushFile(findFile(name, t.loc, "include file"), t.loc);
}

std::string Parser::findFile(const std::string& name, const FileLoc& loc, const std::string& what) {
    namespace fs = std::filesystem;
    std::vector<fs::path> dirs;
    dirs.push_back(fs::path(loc.file).parent_path());
    dirs.push_back(fs::path(path_).parent_path());
    dirs.push_back(kPovRayIncludeDir);
    for (const std::string& d : options_.includePaths) dirs.push_back(d);
    std::string found;
    // Only regular files: a device (/dev/zero) or a pipe would never end or never answer.
    auto regular = [](const fs::path& p) {
        std::error_code ec;
        return fs::is_regular_file(p, ec);
    };
    fs::path relative = fs::path(name).lexically_normal();
    bool external = relative.is_absolute() || (!relative.empty() && *relative.begin() == "..");
    if (external && !options_.allowExternalFiles)
        fail(loc, (what == "include file" ? "#include" : what) + " \"" + name +
                      "\" names a file outside the folders searched (--allow-external-files "
                      "reads it)");
    if (relative.is_absolute()) {
        if (regular(relative)) found = relative.string();
    } else {
        for (const fs::path& d : dirs) {
            fs::path p = (d.empty() ? fs::path(".") : d) / relative;
            if (regular(p)) {
                found = p.lexically_normal().string();
                break;
            }
        }
    }
    if (found.empty()) {
        std::string searched;
        for (const fs::path& d : dirs)
            searched += (searched.empty() ? "" : ", ") + (d.empty() ? "." : d.string());
        fail(loc, "cannot find " + what + " \"" + name + "\" (searched " + searched +
                      "; add folders with --include-path)");
    }
    return found;
}

void Parser::macroDefinition(const Token& t) {
    auto m = std::make_shared<Macro>();
    m->name = expectIdentifier("a macro name").text;
    m->loc = t.loc;
    expect("(");
    if (!peekRaw().is(")")) {
        do {
            m->params.push_back(expectIdentifier("a parameter name").text);
        } while (accept(","));
    }
    expect(")");
    Frame& f = frames_.back();
    m->tokens = f.tokens;
    m->bodyStart = f.pos;
    skipTo({"end"}, t.loc);
    m->bodyEnd = frames_.back().pos - 1;  // the #end token
    std::string name = m->name;
    Value v;
    v.type = Value::Type::Macro;
    v.macro = std::move(m);
    define(name, std::move(v), false);
}

void Parser::callMacro(const Token& name, const Macro& macro) {
    expect("(");
    std::vector<Value> args;
    // An argument that is a bare identifier is passed by reference (POV-Ray 3.7): the name and
    // the scope that holds it, for #declare in the body.
    std::vector<std::optional<std::pair<std::string, size_t>>> refs;
    if (!peek().is(")")) {
        do {
            std::optional<std::pair<std::string, size_t>> ref;
            const Token& first = peek();
            const Frame& f = frames_.back();
            if (first.kind == Token::Kind::Identifier && f.pos + 1 < f.end) {
                const Token& after = (*f.tokens)[f.pos + 1];
                if (after.is(",") || after.is(")"))
                    for (size_t i = scopes_.size(); i-- > 0;)
                        if (scopes_[i].count(first.text)) {
                            ref.emplace(first.text, i);
                            break;
                        }
            }
            bool unused = false;
            args.push_back(parseAnyValue(&unused));
            refs.push_back(std::move(ref));
        } while (accept(","));
    }
    expect(")");
    if (args.size() != macro.params.size())
        fail(name.loc, "macro " + macro.name + " takes " + std::to_string(macro.params.size()) +
                           " parameter(s), given " + std::to_string(args.size()) + " (defined at " +
                           macro.loc.toString() + ")");
    size_t depth = 0;
    for (const Frame& f : frames_) depth += f.kind == Frame::Kind::Macro;
    if (depth >= kMaxMacroDepth)
        fail(name.loc, "macro calls nested deeper than " + std::to_string(kMaxMacroDepth) +
                           " (endless recursion? Glint's fixed limit)");
    Frame f;
    f.tokens = macro.tokens;
    f.pos = macro.bodyStart;
    f.end = macro.bodyEnd;
    f.kind = Frame::Kind::Macro;
    f.from = name.loc;
    f.name = macro.name;
    f.scopes = scopes_.size();
    f.controls = controls_.size();
    scopes_.emplace_back();
    for (size_t i = 0; i < args.size(); ++i) {
        scopes_.back()[macro.params[i]] = std::move(args[i]);
        if (refs[i]) f.references[macro.params[i]] = *refs[i];
    }
    frames_.push_back(std::move(f));
}

std::vector<std::pair<std::string, size_t>> Parser::parameterTargets(
    const std::string& name) const {
    std::vector<std::pair<std::string, size_t>> targets;
    const Frame* macro = nullptr;
    for (size_t k = frames_.size(); k-- > 0 && !macro;)
        if (frames_[k].kind == Frame::Kind::Macro) macro = &frames_[k];
    if (!macro || !scopes_[macro->scopes].count(name)) return targets;
    targets.emplace_back(name, macro->scopes);
    // Follow the reference down, through the parameters of outer macros it names in turn.
    auto ref = macro->references.find(name);
    while (ref != macro->references.end()) {
        targets.push_back(ref->second);
        const Frame* outer = nullptr;
        for (const Frame& fr : frames_)
            if (fr.kind == Frame::Kind::Macro && fr.scopes == ref->second.second) outer = &fr;
        if (!outer) break;
        ref = outer->references.find(ref->second.first);
        if (ref == outer->references.end()) break;
    }
    return targets;
}

// ---- symbols -----------------------------------------------------------------------------------

const Value* Parser::lookup(const std::string& name) const {
    for (size_t i = scopes_.size(); i-- > 0;)
        if (auto it = scopes_[i].find(name); it != scopes_[i].end()) return &it->second;
    return nullptr;
}

Value* Parser::lookupMutable(const std::string& name) {
    for (size_t i = scopes_.size(); i-- > 0;)
        if (auto it = scopes_[i].find(name); it != scopes_[i].end()) return &it->second;
    return nullptr;
}

void Parser::define(const std::string& name, Value value, bool local) {
    (local ? scopes_.back() : scopes_.front())[name] = std::move(value);
}

// ---- directives --------------------------------------------------------------------------------

Token Parser::skipTo(std::initializer_list<const char*> stops, const FileLoc& from) {
    Frame& f = frames_.back();
    int depth = 0;
    while (f.pos < f.end) {
        const Token& t = (*f.tokens)[f.pos++];
        countTokens(1, t.loc);
        if (t.kind != Token::Kind::Directive) continue;
        if (opensBlock(t)) {
            ++depth;
            continue;
        }
        if (t.text == "end" && depth > 0) {
            --depth;
            continue;
        }
        if (depth == 0)
            for (const char* s : stops)
                if (t.text == s) return t;
    }
    fail(from, "this block has no matching #end");
}

void Parser::skipBlock() {
    expect("{");
    for (int depth = 1; depth > 0;) {
        const Token& t = peekRaw();
        if (t.kind == Token::Kind::End) expected("'}'");
        if (t.is("{")) ++depth;
        if (t.is("}")) --depth;
        advance();
    }
}

void Parser::skipParens() {
    expect("(");
    for (int depth = 1; depth > 0;) {
        const Token& t = peekRaw();
        if (t.kind == Token::Kind::End) expected("')'");
        if (t.is("(")) ++depth;
        if (t.is(")")) --depth;
        advance();
    }
}

void Parser::directive(const Token& t) {
    const std::string& d = t.text;
    if (d == "declare" || d == "local") {
        declareDirective(t, d == "local" && frames_.size() > 1);
    } else if (d == "include") {
        includeDirective(t);
    } else if (d == "macro") {
        macroDefinition(t);
    } else if (d == "if") {
        expect("(");
        bool c = parseFloat() != 0;
        expect(")");
        ifDirective(t, c);
    } else if (d == "ifdef" || d == "ifndef") {
        expect("(");
        Token name = expectIdentifier("an identifier");
        const Value* v = lookup(name.text);
        bool defined = v != nullptr;
        if (defined && peekRaw().is("[")) {
            if (v->type != Value::Type::Array)
                fail(name.loc, "'" + name.text + "' is not an array");
            std::shared_ptr<Array> array = v->array;
            defined = array->at(parseIndices(*array, name)).has_value();
        }
        expect(")");
        ifDirective(t, d == "ifdef" ? defined : !defined);
    } else if (d == "else" || d == "elseif") {
        if (controls_.empty() || controls_.back().kind == Control::Kind::While ||
            controls_.back().kind == Control::Kind::For)
            fail(t.loc, "#" + d + " without #if");
        // A switch falls through into #else; an #if branch that ran skips the rest.
        if (controls_.back().kind == Control::Kind::Switch && d == "else") return;
        skipTo({"end"}, t.loc);
        controls_.pop_back();
    } else if (d == "end") {
        endDirective(t);
    } else if (d == "while") {
        whileDirective(t);
    } else if (d == "for") {
        forDirective(t);
    } else if (d == "switch") {
        switchDirective(t);
    } else if (d == "case" || d == "range") {
        if (controls_.empty() || controls_.back().kind != Control::Kind::Switch)
            fail(t.loc, "#" + d + " outside #switch");
        // Reached while running an earlier case: POV-Ray falls through to #break, so the
        // condition is read and ignored.
        expect("(");
        parseFloat();
        if (d == "range") {
            expect(",");
            parseFloat();
        }
        expect(")");
    } else if (d == "break") {
        size_t i = controls_.size();
        while (i > 0 && controls_[i - 1].kind == Control::Kind::If) --i;
        if (i == 0 || controls_[i - 1].frame != frames_.size() - 1)
            fail(t.loc, "#break outside #switch, #while or #for");
        // Leave every #if inside the block, then the block itself.
        for (size_t k = controls_.size(); k > i; --k) skipTo({"end"}, t.loc);
        skipTo({"end"}, t.loc);
        controls_.resize(i - 1);
    } else if (d == "undef") {
        Token name = expectIdentifier("an identifier");
        for (size_t i = scopes_.size(); i-- > 0;)
            if (scopes_[i].erase(name.text)) break;
    } else if (d == "version") {
        version_ = parseFloat();
        accept(";");
    } else if (d == "default") {
        expect("{");
        for (;;) {
            const Token& k = peek();
            if (k.is("}")) break;
            if (k.is("texture")) {
                next();
                expect("{");
                parseTextureItems(defaultTexture_, k);
            } else if (k.is("pigment") || k.is("finish") || k.is("normal")) {
                parseTextureItems(defaultTexture_, k);
            } else {
                expected("texture, pigment, finish or normal");
            }
        }
        expect("}");
    } else if (d == "debug" || d == "warning") {
        std::string s = parseString();
        if (d == "debug")
            std::cerr << s << std::flush;
        else
            builder_.warn(t.loc, "#warning: " + s);
    } else if (d == "error") {
        fail(t.loc, "#error: " + parseString());
    } else if (d == "fopen" || d == "fclose" || d == "read" || d == "write") {
        fail(t.loc, "#" + d + " (file input and output) is not supported");
    } else {
        fail(t.loc, "unknown directive #" + d);
    }
}

void Parser::ifDirective(const Token& t, bool condition) {
    for (;;) {
        if (condition) {
            controls_.push_back({Control::Kind::If, frames_.size() - 1, 0, {}, 0, 1, t.loc});
            return;
        }
        Token s = skipTo({"else", "elseif", "end"}, t.loc);
        if (s.text == "end") return;
        if (s.text == "else") {
            condition = true;
            continue;
        }
        expect("(");
        condition = parseFloat() != 0;
        expect(")");
    }
}

void Parser::whileDirective(const Token& t) {
    size_t conditionPos = frames_.back().pos;
    expect("(");
    bool c = parseFloat() != 0;
    expect(")");
    if (c) countIteration(t.loc);
    if (c)
        controls_.push_back(
            {Control::Kind::While, frames_.size() - 1, conditionPos, {}, 0, 1, t.loc});
    else
        skipTo({"end"}, t.loc);
}

void Parser::forDirective(const Token& t) {
    expect("(");
    Token var = expectIdentifier("the loop variable");
    expect(",");
    double start = parseFloat();
    expect(",");
    double end = parseFloat();
    double step = 1;
    if (accept(",")) step = parseFloat();
    expect(")");
    if (step == 0) fail(t.loc, "#for step must not be 0");
    bool local = frames_.size() > 1;
    define(var.text, Value::ofFloat(start), local);
    bool run = step > 0 ? start <= end : start >= end;
    if (run) countIteration(t.loc);
    if (run)
        controls_.push_back({Control::Kind::For, frames_.size() - 1, frames_.back().pos, var.text,
                             end, step, t.loc});
    else
        skipTo({"end"}, t.loc);
}

void Parser::switchDirective(const Token& t) {
    expect("(");
    double value = parseFloat();
    expect(")");
    for (;;) {
        Token s = skipTo({"case", "range", "else", "end"}, t.loc);
        if (s.text == "end") return;
        bool match = s.text == "else";
        if (!match) {
            expect("(");
            double a = parseFloat();
            if (s.text == "range") {
                expect(",");
                double b = parseFloat();
                match = value >= a && value <= b;
            } else {
                // POV-Ray compares with its EPSILON (1e-10) so that computed cases match.
                match = std::abs(value - a) < 1e-10;
            }
            expect(")");
        }
        if (match) {
            controls_.push_back({Control::Kind::Switch, frames_.size() - 1, 0, {}, 0, 1, t.loc});
            return;
        }
    }
}

void Parser::endDirective(const Token& t) {
    if (controls_.empty() || controls_.back().frame != frames_.size() - 1)
        fail(t.loc, "#end without an open #if, #while, #for, #switch or #macro");
    Control c = controls_.back();
    switch (c.kind) {
        case Control::Kind::If:
        case Control::Kind::Switch:
            controls_.pop_back();
            return;
        case Control::Kind::While:
            controls_.pop_back();
            frames_.back().pos = c.loopPos;
            whileDirective(Token{Token::Kind::Directive, "while", 0, c.loc});
            return;
        case Control::Kind::For: {
            Value* v = lookupMutable(c.forVariable);
            if (!v || v->type != Value::Type::Float)
                fail(t.loc,
                     "the #for variable " + c.forVariable + " was undefined or changed type");
            v->f += c.forStep;
            if (c.forStep > 0 ? v->f <= c.forEnd : v->f >= c.forEnd) {
                countIteration(c.loc);
                frames_.back().pos = c.loopPos;
            } else {
                controls_.pop_back();
            }
            return;
        }
    }
}

void Parser::countIteration(const FileLoc& loc) {
    if (++iterations_ > options_.limits.iterations)
        overLimit(loc, "#while and #for loops run (all of the scene's together; an endless loop?)",
                  "iterations", options_.limits.iterations);
}

}  // namespace glint::pov
