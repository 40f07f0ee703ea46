// SPDX-License-Identifier: Apache-2.0
// The POV-Ray SDL parser. One class, its parts in one file per concern:
//   token_stream.cpp  files, #include, macros, and the directives that steer the token stream
//   declarations.cpp  #declare and #local, and the values they accept
//   expressions.cpp   float, vector, colour and string expressions
//   functions.cpp     the built-in functions
//   objects.cpp       geometric objects, CSG and transformations
//   objects_mesh.cpp  triangles, meshes and polygons
//   objects_numeric.cpp  isosurface, blob, poly/cubic/quartic/polynomial, bicubic_patch
//   user_functions.cpp   function { } in the implicit shape's expression syntax
//   materials.cpp     texture, pigment, finish, interior
//   scene_items.cpp   camera, light_source, global_settings, background, the top level
//   emit.cpp          the parsed scene handed to Glint's SceneBuilder
// Directives are handled where the token stream is read, as in POV-Ray, so they may appear
// anywhere between tokens (inside objects, in macro bodies, between vector components).
#pragma once

#include "scene/pov/value.h"
#include "scene/scene_builder.h"

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace glint::pov {

struct Options {
    /// Folders searched for #include after the scene's own folder and POV-Ray's include folder.
    std::vector<std::string> includePaths;
    /// Unsupported features are errors instead of warnings.
    bool strict = false;
    /// POV-Ray's `clock`.
    double clock = 0;
    int imageWidth = 800, imageHeight = 600;
    /// Bounds on the parser's work; SceneOverrides::povLimits, raised by --pov-limit.
    PovLimits limits;
    /// #include reads only files inside the folders it searches (the scene's, POV-Ray's
    /// include folder, includePaths): an absolute name or one that climbs out with ".." is
    /// refused, as glTF's external URIs are, unless this is set (--allow-external-files).
    bool allowExternalFiles = false;
};

/// Limits that bound the parser's C++ stack: fixed, as a deeper stack is not Glint's to give.
/// Recursive-descent levels (parentheses, prefix operators, nested objects, textures, macro
/// arguments), counted together.
constexpr int kMaxNesting = 200;
/// Macro calls inside one another.
constexpr size_t kMaxMacroDepth = 100;
/// Files being read, the scene and the #includes inside one another.
constexpr size_t kMaxIncludeDepth = 200;
/// CSG nodes inside one another, declared objects reused inside others included; the scene's
/// hand-over to Glint walks them recursively.
constexpr int kMaxObjectHeight = 200;
/// Declared functions calling one another, callee inside callee.
constexpr int kMaxFunctionDepth = 200;
/// POV-Ray's own limit on an array's dimensions.
constexpr size_t kMaxArrayDimensions = 5;

/// POV-Ray's str(value, length, precision): a negative length pads with zeros, a negative
/// precision means 6 digits.
std::string formatNumber(double v, double length, double precision);

/// The pieces one after another, in one string: text built in loops (function bodies, blob
/// fields) without a temporary per '+'.
template <typename... Parts>
std::string cat(const Parts&... parts) {
    std::string s;
    (s += ... += parts);
    return s;
}

/// A number in the implicit shape's expression syntax: every digit a double has, a negative
/// one parenthesised so that it follows any operator.
std::string functionNumber(double v);

class Parser {
  public:
    Parser(const std::string& path, SceneBuilder& builder, Options options);
    /// Parses the whole scene and describes it to the builder.
    void run();

  private:
    /// One level of the parser's recursion, for as long as it lives: past kMaxNesting levels
    /// it is an error at the next token.
    class Nest {
      public:
        explicit Nest(Parser& p);
        ~Nest() { --p_.nesting_; }
        Nest(const Nest&) = delete;
        Nest& operator=(const Nest&) = delete;

      private:
        Parser& p_;
    };

    // ---- limits (token_stream.cpp) ----
    /// An error at `loc`: `what` went past PovLimits' `name`, which is `limit`.
    [[noreturn]] void overLimit(const FileLoc& loc, const std::string& what, const char* name,
                                uint64_t limit) const;
    /// Counts `n` tokens read (or array elements made) against PovLimits::tokens.
    void countTokens(uint64_t n, const FileLoc& loc) {
        tokensRead_ += n;
        if (tokensRead_ > options_.limits.tokens) tokensOverLimit(loc);
    }
    [[noreturn]] void tokensOverLimit(const FileLoc& loc) const;
    /// Moves past the current token, counting it.
    void advance() {
        Frame& f = frames_.back();
        countTokens(1, (*f.tokens)[f.pos].loc);
        ++f.pos;
    }
    /// Counts `n` object nodes made against PovLimits::objects.
    void countObjects(uint64_t n, const FileLoc& loc);
    /// Counts one pass through a #while or #for body against PovLimits::iterations.
    void countIteration(const FileLoc& loc);
    /// A string value made at `loc`, checked against PovLimits::string.
    Value stringValue(std::string s, const FileLoc& loc) const;
    /// Makes `child` an operand of `parent`, within kMaxObjectHeight.
    void adopt(Object& parent, Object child, const FileLoc& loc) const;

    // ---- token stream (token_stream.cpp) ----
    struct Frame {
        std::shared_ptr<const TokenList> tokens;
        size_t pos = 0, end = 0;
        enum class Kind { File, Macro } kind = Kind::File;
        /// Where the file was included or the macro called.
        FileLoc from;
        std::string name;
        size_t scopes = 0, controls = 0;
        /// A macro's parameters given a bare identifier, which POV-Ray passes by reference: the
        /// identifier and the scope it was found in.
        std::map<std::string, std::pair<std::string, size_t>> references;
    };
    struct Control {
        enum class Kind { If, While, For, Switch } kind;
        size_t frame = 0;
        /// #while: where its condition starts; #for: where its body starts.
        size_t loopPos = 0;
        std::string forVariable;
        double forEnd = 0, forStep = 1;
        FileLoc loc;
    };

    /// The next token, after any directives and macro calls before it have been carried out.
    const Token& peek();
    /// The next token as it is: a directive is not carried out (expressions end there).
    const Token& peekRaw();
    Token next();
    bool accept(const char* symbol);
    void expect(const char* symbol);
    /// Consumes an identifier and returns it.
    Token expectIdentifier(const char* what);
    [[noreturn]] void fail(const FileLoc& loc, const std::string& message) const;
    /// "expected W, found T" at the next token.
    [[noreturn]] void expected(const std::string& what);
    void warnOnce(const FileLoc& loc, const std::string& feature);
    /// An unsupported feature: a warning once per feature and file, an error with --strict.
    void unsupported(const FileLoc& loc, const std::string& feature);

    void pushFile(const std::string& path, const FileLoc& from);
    void popFrame();
    void directive(const Token& t);
    void includeDirective(const Token& t);
    /// The file `name` as #include finds it (the including file's folder, the scene's,
    /// POV-Ray's include folder, then includePaths), for `what` ("include file", "image
    /// file"); an error at `loc` naming the folders searched when it is not there.
    std::string findFile(const std::string& name, const FileLoc& loc, const std::string& what);
    void declareDirective(const Token& t, bool local);
    /// What #declare and macro arguments accept: an expression, or an object, texture,
    /// pigment, finish, ... block. `needsSemicolon`: a float, vector, colour or string.
    Value parseAnyValue(bool* needsSemicolon);
    void macroDefinition(const Token& t);
    void callMacro(const Token& name, const Macro& macro);
    /// Where #declare of `name` assigns when it is a parameter of the macro being run: the
    /// parameter and, through references, the identifiers it stands for (each with its scope);
    /// empty when it is none. Found before the value is read: reading an object's value to its
    /// end can leave the macro's body, and its frame.
    std::vector<std::pair<std::string, size_t>> parameterTargets(const std::string& name) const;
    void ifDirective(const Token& t, bool condition);
    void whileDirective(const Token& t);
    void forDirective(const Token& t);
    void switchDirective(const Token& t);
    void endDirective(const Token& t);
    /// Skips tokens of the current frame up to the directive that ends the current branch: one
    /// of `stops` at this nesting level (returned), or fails at end of file.
    Token skipTo(std::initializer_list<const char*> stops, const FileLoc& from);
    /// Skips the rest of a skipped block: a balanced "{ ... }" (photons { }, radiosity { }).
    void skipBlock();

    // ---- symbols ----
    const Value* lookup(const std::string& name) const;
    Value* lookupMutable(const std::string& name);
    void define(const std::string& name, Value value, bool local);

    // ---- expressions (expressions.cpp) ----
    /// Any expression or identifier; numbers, vectors, colours and strings are computed.
    Value parseExpression();
    double parseFloat();
    /// Whether the next token starts a float expression: the optional value after a keyword
    /// (`metallic 0.5`, `hollow off`).
    bool startsFloat();
    /// A vector of at least `dims` components; a float is promoted to all of them.
    Vec3d parseVector3();
    std::array<double, 5> parseVectorN(int dims);
    Colour5 parseColour();
    std::string parseString();
    Value parseConditional(bool inVector);
    Value parseOr(bool inVector);
    Value parseAnd(bool inVector);
    Value parseComparison(bool inVector);
    Value parseSum(bool inVector);
    Value parseProduct(bool inVector);
    Value parseUnary(bool inVector);
    Value parsePostfix(bool inVector);
    Value parsePrimary(bool inVector);
    Value parseFunction(const Token& name);
    Value parseColourKeyword(const Token& t);
    Value parseVectorLiteral();
    /// The indices of an element access `name[i][j]`, checked against the array's sizes.
    std::vector<int> parseIndices(const Array& array, const Token& name);
    /// The declared value of `type` that the next tokens name, an identifier or an array
    /// element (NAME[i]...), consumed; nothing, with nothing consumed, when they name none.
    std::optional<Value> acceptDeclared(Value::Type type);
    /// Skips a parenthesised list: "( ... )".
    void skipParens();

    // ---- objects (objects.cpp) ----
    bool isObjectKeyword(const Token& t) const;
    Object parseObject();
    // An object's start, `type` in its own object space at the token, and its opening brace.
    Object openObject(const Token& t, const char* type, bool solid);
    /// The object's modifiers through its closing '}'.
    void parseObjectModifiers(Object& o);
    /// One modifier; false (nothing read) at the closing '}'.
    bool parseObjectModifier(Object& o);
    bool parseTransformation(Transform* t);
    Transform parseTransformBlock();
    Object parseCsg(const Token& t, const char* type);
    Object parseMesh(const Token& t);
    Object parseMesh2(const Token& t);
    Object parsePolygon(const Token& t);
    Object parseTriangle(const Token& t, bool smooth);

    Object parseIsosurface(const Token& t);
    Object parseBlob(const Token& t);
    Object parseSuperellipsoid(const Token& t);
    Object parsePoly(const Token& t);
    Object parseBicubicPatch(const Token& t);
    /// A poly's container from its bounded_by or clipped_by (`clip`), when that is a box or
    /// a sphere in the poly's own axes; false when it is not.
    bool polyContainer(Object& o, const Object& bound, bool clip);

    // ---- functions (user_functions.cpp) ----
    struct FunctionTranslator;
    /// `function [(params)] { body }`, from the keyword on.
    std::shared_ptr<Function> parseFunctionDeclaration();
    /// A function's body after its '{', through its '}'; `names` maps POV-Ray's parameter
    /// names to the implicit's.
    void parseFunctionBody(const std::map<std::string, std::string>& names, Function* f);
    /// Gives a declared function its name (unique in the scene).
    void nameFunction(Function* f, const std::string& declared);
    std::string uniqueFunctionName(const std::string& base);
    std::shared_ptr<const Function> helperFunction(const std::string& name, int params,
                                                   const char* body);
    /// The implicit's user-function declarations `f` needs, callees first.
    static std::vector<std::string> functionDeclarations(const Function& f);

    // ---- materials (materials.cpp) ----
    Texture parseTexture(const Texture* base);
    void parseTextureItems(Texture& tex, const Token& start);
    Pigment parsePigment(const Pigment* base);
    /// A pigment's items up to (not including) `close`: "}" in pigment { }, "]" in a
    /// pigment_map's entry.
    void parsePigmentBody(Pigment& p, const char* close);
    /// pigment_map { [value pigment items] ... }: its entries as a colour map when they are
    /// plain colours; empty (and a warning) when one is a pattern.
    std::vector<MapEntry> parsePigmentMap();
    Finish parseFinish(const Finish* base);
    Interior parseInterior(const Interior* base);
    std::vector<MapEntry> parseColourMap();
    /// `map` as the pattern texture's colour_map parameter, added to `params`.
    static void addColourMap(const std::vector<MapEntry>& map, const FileLoc& loc,
                             ParamSet* params);
    /// normal { [IDENTIFIER] pattern [amount] modifiers }, from its '{'; `base` is re-opened.
    Normal parseNormal(const Normal* base);
    /// What follows a pattern's keyword: gradient's vector, the spirals' arms.
    void parsePatternArguments(const Token& keyword, ObjectDesc& pattern);
    /// A `pattern` texture for the pattern `keyword` names, its arguments read: what a
    /// pigment's and a normal's pattern both start from.
    ObjectDesc parsePatternHead(const Token& keyword);
    /// A modifier that pigment and normal patterns share (turbulence, octaves, frequency, the
    /// wave types, ...): its value into `pattern`; false when `w` is none.
    bool parsePatternModifier(const Token& w, ObjectDesc& pattern);
    /// `material { texture interior }` applied to an object.
    void parseMaterial(Object& o);
    /// image_map { [type] "file" [gamma G] items }, from its '{' (image_map.cpp): the `image`
    /// texture's description, its file found as #include finds one.
    ObjectDesc parseImageMap(const Token& keyword);
    /// Whether `name` is a pattern Glint's pattern texture has.
    static bool isPigmentPattern(const std::string& name);

    // ---- layered and patterned textures (textures.cpp) ----
    /// `top` (with its layers) laid over `base`, as POV-Ray layers a texture written after
    /// another on one object or in one #declare; an error at `loc` where either is patterned.
    Texture layerOver(Texture top, const Texture& base, const FileLoc& loc) const;
    /// A declared pigment where a texture's items are read (texture { P }), as its pigment.
    bool acceptDeclaredPigment(Texture& tex);
    /// `w`, just read in a texture's items, when it is a pattern keyword (with a block
    /// pattern's textures after it), a texture_map or a modifier of the texture's pattern:
    /// read into tex.map; false when it is none of those.
    bool parsePatternedTextureItem(Texture& tex, const Token& w);
    /// texture_map { [value texture items] ... }, from its '{', into `map`'s entries.
    void parseTextureMap(TextureMap& map);
    /// A texture_map entry's items, up to its ']'.
    void parseTextureEntry(Texture& tex);

    // ---- scene items (scene_items.cpp) ----
    void parseTopLevel();
    Camera parseCamera(const Camera* base);
    Light parseLight(const Light* base);
    void parseGlobalSettings();
    void parseBackground();
    /// sky_sphere { [IDENTIFIER] pigment { } transformations }: the pigment rays that leave see,
    /// the sky's transformations folded into its placement; none without a pigment.
    std::optional<Pigment> parseSkySphere();
    /// looks_like { OBJECT modifiers }: the object at `at`, the light's place, casting no shadows.
    Object parseLooksLike(const Vec3d& at);
    /// Moves a top-level light's looks_like object into the scene's objects.
    void takeLooksLike(Light& l);
    void emitSkySphere();

    // ---- emit (emit.cpp) ----
    void emitScene();
    void emitObject(const Object& o, const Transform& worldFromParent,
                    const std::shared_ptr<const Texture>& inherited,
                    const std::shared_ptr<const Interior>& inheritedInterior,
                    const Transform& worldFromInheritedPigment);
    std::string materialFor(const Texture* tex, const Interior* interior,
                            const Transform& worldFromPigment, const FileLoc& loc);
    /// The classic material of a plain texture's top layer (the default texture for null), its
    /// pigment placed by `worldFromPigment` and its normal under the same transformations as
    /// the pigment (after its own).
    std::string classicFor(const Texture* tex, const Interior* interior,
                           const Transform& worldFromPigment, const FileLoc& loc);
    /// A layered texture's `layered` material or a patterned one's `blend` (emit_textures.cpp),
    /// its layers' and entries' materials named before it.
    std::string compositeFor(const Texture& t, const Interior* interior,
                             const Transform& worldFromPigment, const FileLoc& loc);
    /// The Glint shape for `o`; `inner` receives a placement to apply after o's own (a CSG
    /// reduced to one operand). `isOperand`: o is a CSG operand, so it must be a solid.
    ObjectDesc shapeDesc(const Object& o, const FileLoc& loc, bool isOperand, Transform* inner);
    bool isSolid(const Object& o) const;
    void emitCamera();
    void emitLight(const Light& l, const Transform& worldFromLight);
    /// The area_* parameters of a light with an area_light (glint/area_grid.h).
    void emitAreaGrid(const Light& l, const Transform& worldFromLight, ObjectDesc* d);

    std::string path_;
    SceneBuilder& builder_;
    Options options_;
    std::vector<Frame> frames_;
    std::vector<Control> controls_;
    std::vector<std::unordered_map<std::string, Value>> scopes_;
    std::set<std::pair<std::string, std::string>> warned_;

    // The scene as parsed.
    std::optional<Camera> camera_;
    std::vector<Light> lights_;
    std::vector<Object> objects_;
    std::optional<Colour5> background_;
    /// The sky_sphere's pigment, with the sky's transformations folded into its placement.
    std::optional<Pigment> sky_;
    Texture defaultTexture_;
    double assumedGamma_ = 1, version_ = 3.7;
    bool assumedGammaGiven_ = false;
    int maxTraceLevel_ = 5;
    double adcBailout_ = 1.0 / 255;
    std::array<double, 3> ambientLight_ = {1, 1, 1};
    std::map<std::tuple<const Texture*, const Interior*, std::string>, std::string> materials_;
    int materialCount_ = 0;
    std::map<std::string, int> functionNames_;
    std::map<std::string, std::shared_ptr<const Function>> helpers_;
    /// Each file's tokens, read once however often it is included.
    std::map<std::string, std::shared_ptr<const TokenList>> fileTokens_;

    // What the scene has asked so far, against options_.limits.
    int nesting_ = 0;
    /// Directives being read, one inside another's head (#declare #declare ...) when above 1.
    int directiveDepth_ = 0;
    uint64_t tokensRead_ = 0, iterations_ = 0, objectsMade_ = 0;
};

}  // namespace glint::pov
