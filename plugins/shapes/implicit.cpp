// SPDX-License-Identifier: Apache-2.0
/**
 * implicit — POV-Ray's isosurface: the solid f(p) < threshold within a `contained_by` box or
 * sphere, for f an expression in POV-Ray's function syntax or a built-in, found by a choice of
 * root finders.
 *
 * | parameter        | type     | default        | meaning                                       |
 * |------------------|----------|----------------|-----------------------------------------------|
 * | expression       | string   | ""             | f(x, y, z) in POV-Ray's function syntax       |
 * | builtin          | string   | ""             | or a built-in f (see below)                   |
 * | functions        | string[] | []             | user functions "name(a, b) = body"            |
 * | threshold        | float    | 0              | the surface is f = threshold                  |
 * | open             | bool     | false          | no caps where the solid meets the container   |
 * | max_gradient     | float    | 1.1            | bound on abs(grad f) (POV-Ray's)              |
 * | accuracy         | float    | 0.001          | length where the searches stop subdividing    |
 * | max_trace        | int      | 0              | crossings per ray (0: all, see below)         |
 * | method           | string   | "auto"         | root finder (see below)                       |
 * | step             | float    | 0.01           | sample spacing of "newton"                    |
 * | contained_by     | string   | "box"          | "box" or "sphere"                             |
 * | container_min    | vec3     | [-1, -1, -1]   | the box's lower corner                        |
 * | container_max    | vec3     | [1, 1, 1]      | the box's upper corner                        |
 * | container_center | vec3     | [0, 0, 0]      | the sphere's centre                           |
 * | container_radius | float    | 1              | the sphere's radius                           |
 * | radius           | float    | 1              | builtins "sphere" and "noise"                 |
 * | major_radius     | float    | 1              | builtin "torus" (about y)                     |
 * | minor_radius     | float    | 0.25           | builtin "torus"                               |
 * | period           | float    | 1              | builtin "gyroid"                              |
 * | exponents        | float[]  | [1, 1]         | builtin "superellipsoid": POV-Ray's e, n      |
 * | centers          | vec3[]   | []             | builtins "blob" and "sdf": component centres  |
 * | radii            | float[]  | []             | builtins "blob" and "sdf": component radii    |
 * | strengths        | float[]  | []             | builtin "blob": component strengths           |
 * | smoothness       | float    | 0.25           | builtin "sdf": smooth-union radius            |
 * | box_centers      | vec3[]   | []             | builtin "sdf": box centres                    |
 * | box_half_sizes   | vec3[]   | []             | builtin "sdf": box half sizes                 |
 * | box_rounding     | float    | 0              | builtin "sdf": boxes' edge radius             |
 * | capsule_starts   | vec3[]   | []             | builtin "sdf": capsules' ends                 |
 * | capsule_ends     | vec3[]   | []             | builtin "sdf": capsules' other ends           |
 * | capsule_radii    | float[]  | []             | builtin "sdf": capsule radii                  |
 * | torus_centers    | vec3[]   | []             | builtin "sdf": tori (about y)                 |
 * | torus_major_radii | float[] | []             | builtin "sdf": tori's ring radii              |
 * | torus_minor_radii | float[] | []             | builtin "sdf": tori's tube radii              |
 * | amplitude        | float    | 0.25           | builtin "noise": displacement                 |
 * | frequency        | float    | 4              | builtin "noise": noise cells per unit         |
 *
 * The expression uses x, y, z, pi, + - * / ^, unary minus, < <= = != >= > & |, and abs min max
 * sqrt pow exp log (base 10, as POV-Ray's) ln sin cos tan asin acos atan2 floor mod select,
 * f_noise3d (POV-Ray's functions.inc noise in [0, 1], the pattern texture's noise, generator 2:
 * POV-Ray's default noise_generator), and the user functions. It is compiled once into a tape that
 * evaluates f, its gradient (forward-mode automatic differentiation) and enclosures of f and of
 * its slope over a ray segment (interval arithmetic, each bound rounded outward by an ulp).
 * Built-ins: "sphere", "torus", "gyroid" (sin kx cos ky + sin ky cos kz + sin kz cos kx, k = 2 pi /
 * period), "superellipsoid", "blob" (POV-Ray's field, sum of strength (1 - r^2 / radius^2)^2; the
 * solid is where the field exceeds threshold, which must be positive), "sdf" (the smooth union, of
 * radius `smoothness`, of exact distance functions: spheres of `centers` and `radii`, boxes of
 * `box_centers` and `box_half_sizes` with edges rounded by `box_rounding`, capsules from
 * `capsule_starts` to `capsule_ends` of `capsule_radii`, and tori about y at `torus_centers`),
 * "heart", "barth" (Barth's sextic), "noise" (the sphere of `radius` displaced outward by amplitude
 * f_noise3d(frequency p)). sphere, torus and sdf are distance functions, gyroid has a known bound
 * (sqrt 3 k) and noise 1 + sqrt 3 |amplitude| frequency 3.43 (the noise's slope along an axis is at
 * most 7 x 0.48985582 = 3.43, derived in common/noise/povray_noise.h): they declare a Lipschitz
 * bound. f_noise3d's enclosure over a box is its value at the centre plus or minus 3.43 times the
 * sum of the half-widths, widened by its evaluation error (a bound on rounding and on the 1e-19
 * steps where POV-Ray's cells below zero begin 1e-10 early), rounded outward; its slope's is 3.43
 * per axis.
 *
 * "method": "interval" (subdivision on interval enclosures down to the float resolution of t,
 * guaranteed to find the first crossing: the reference), "bisection" (POV-Ray's, on the bound
 * max_gradient, with POV-Ray's warning at the end when a larger gradient was seen), "sphere"
 * and "sphere_relaxed" (sphere tracing on the bound, plain and over-relaxed), "segment"
 * (segment tracing on local bounds from the enclosure of the slope: it needs no declared bound
 * and ignores one), "newton" (brackets found
 * by sampling every `step`, refined by safeguarded Newton), "polynomial" (for f a polynomial of
 * degree up to 16: exact real-root isolation of its restriction to the ray), "convex" (for f
 * known convex, the built-in superellipsoid with e, n <= 2: at most two roots along a ray, found
 * from the end tangents' lower envelope). "auto" is "polynomial" for a polynomial f, else
 * "convex" for a convex one, else "segment" when a bound is declared (max_gradient given, or a
 * built-in's own), else "interval". The bound used
 * by bisection and the tracers is max_gradient when given, else the built-in's, else 1.1.
 * Every method refines the crossing it finds to the float resolution of t; `accuracy` is where
 * its search stops looking. Normals are grad f; the hit's error bound is the bracket's width
 * along the ray plus abs(f) / abs(grad f) at the hit. A tangent touch that does not cross is
 * not a hit. Unless `open`, the solid is closed by the container where f < threshold there
 * (POV-Ray's caps), so it is a CSG operand. POV-Ray reports one crossing per ray unless
 * max_trace is raised; Glint's CSG and shadows need them all, so 0 (all) is the default, and
 * max_trace N reports only the first N crossings after the ray's origin.
 */
#include <glint/glint.h>

#include "implicit/builtins.h"
#include "implicit/container.h"
#include "implicit/parser.h"
#include "implicit/root_finders.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::Vec3f;
namespace im = glint::implicit;

struct Config {
    im::Tape tape;
    double level = 0;
    im::Container container;
    bool open = false;
    int maxTrace = 0;
    im::FinderSettings finder;
    bool monitored = false;  // the method relies on the bound: POV-Ray's warning applies
    glint::FileLoc gradientLoc;
};

// The compiled function, from the expression or the built-in; errors at the parameter.
void compileFunction(const glint::ParamDict& params, Config* cfg, double* declaredBound) {
    std::string expression = params.getString("expression");
    std::string builtin = params.getString("builtin");
    std::vector<std::string> functions = params.getStrings("functions");
    im::BuiltinParams bp;
    bp.radius = params.getDouble("radius");
    bp.majorRadius = params.getDouble("major_radius");
    bp.minorRadius = params.getDouble("minor_radius");
    bp.period = params.getDouble("period");
    bp.smoothness = params.getDouble("smoothness");
    bp.amplitude = params.getDouble("amplitude");
    bp.frequency = params.getDouble("frequency");
    std::vector<float> exps = params.getFloats("exponents");
    bp.centers = params.getVec3ds("centers");
    auto doubles = [&](const char* name) {
        std::vector<double> v;
        for (float x : params.getFloats(name)) v.push_back(double(x));
        return v;
    };
    bp.radii = doubles("radii");
    bp.strengths = doubles("strengths");
    bp.boxCenters = params.getVec3ds("box_centers");
    bp.boxHalfSizes = params.getVec3ds("box_half_sizes");
    bp.boxRounding = params.getDouble("box_rounding");
    bp.capsuleStarts = params.getVec3ds("capsule_starts");
    bp.capsuleEnds = params.getVec3ds("capsule_ends");
    bp.capsuleRadii = doubles("capsule_radii");
    bp.torusCenters = params.getVec3ds("torus_centers");
    bp.torusMajorRadii = doubles("torus_major_radii");
    bp.torusMinorRadii = doubles("torus_minor_radii");
    std::vector<const char*> builtinParams = {
        "radius", "major_radius", "minor_radius", "period",    "exponents", "centers",
        "radii",  "strengths",    "smoothness",   "amplitude", "frequency"};
    for (const char* name : im::kSdfPrimitiveParams) builtinParams.push_back(name);
    for (const char* name : builtinParams)
        if (params.given(name) && !im::builtinUses(builtin, name))
            params.error(name, builtin.empty() ? "is a parameter of built-in functions only"
                                               : "is not used by builtin \"" + builtin + "\"");
    if (expression.empty() == builtin.empty())
        params.error(expression.empty() ? "builtin" : "expression",
                     "give exactly one of \"expression\" and \"builtin\"");
    if (!builtin.empty() && !functions.empty())
        params.error("functions", "user functions are for \"expression\"");
    if (exps.size() != 2) params.error("exponents", "must hold two values, e and n");
    bp.exponentE = double(exps[0]);
    bp.exponentN = double(exps[1]);

    im::TapeBuilder builder;
    im::ExpressionParser parser(builder);
    *declaredBound = std::numeric_limits<double>::infinity();
    if (!builtin.empty()) {
        im::BuiltinFunction bf;
        try {
            bf = im::builtinFunction(builtin, bp);
        } catch (const std::invalid_argument& e) {
            std::string m = e.what();
            size_t colon = m.find(": ");
            params.error(m.substr(0, colon), m.substr(colon + 2));
        }
        if (bf.solidAbove && !(params.getDouble("threshold") > 0))
            params.error("threshold", "must be positive for a blob (POV-Ray's default is 1)");
        for (const std::string& fn : bf.functions) parser.declare(fn);
        cfg->tape = builder.finish(parser.parse(bf.expression));
        if (bf.solidAbove) cfg->level = -cfg->level;
        *declaredBound = bf.lipschitz;
        cfg->finder.convex = bf.convex;
        return;
    }
    for (size_t i = 0; i < functions.size(); ++i) {
        try {
            parser.declare(functions[i]);
        } catch (const im::ParseError& e) {
            params.error("functions", "entry " + std::to_string(i + 1) + ", column " +
                                          std::to_string(e.column) + ": " + e.what());
        } catch (const std::exception& e) {
            params.error("functions", "entry " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    try {
        cfg->tape = builder.finish(parser.parse(expression));
    } catch (const im::ParseError& e) {
        params.error("expression", "column " + std::to_string(e.column) + ": " + e.what());
    } catch (const std::exception& e) {
        params.error("expression", e.what());
    }
}

class Implicit final : public glint::Shape {
  public:
    explicit Implicit(Config cfg) : cfg_(std::move(cfg)) {
        if (cfg_.monitored) {
            monitor_ = std::make_unique<im::GradientMonitor>(cfg_.finder.lipschitz);
            cfg_.finder.monitor = monitor_.get();
        }
    }
    // POV-Ray warns once the render is over; a shape lives as long as the render.
    ~Implicit() override {
        if (monitor_ && monitor_->exceeded())
            std::fprintf(stderr, "%s: warning: implicit: %s\n", cfg_.gradientLoc.toString().c_str(),
                         monitor_->warning().c_str());
    }

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Config cfg;
        cfg.level = params.getDouble("threshold");
        if (!std::isfinite(cfg.level)) params.error("threshold", "must be finite");
        double declared;
        compileFunction(params, &cfg, &declared);
        cfg.open = params.getBool("open");
        double maxGradient = params.getDouble("max_gradient");
        if (!(maxGradient > 0) || std::isinf(maxGradient))
            params.error("max_gradient", "must be positive and finite");
        double accuracy = params.getDouble("accuracy");
        if (!(accuracy > 0) || std::isinf(accuracy))
            params.error("accuracy", "must be positive and finite");
        cfg.maxTrace = params.getInt("max_trace");
        if (cfg.maxTrace < 0) params.error("max_trace", "must be 0 (all crossings) or more");
        double step = params.getDouble("step");
        if (!(step > 0) || std::isinf(step)) params.error("step", "must be positive and finite");

        std::string kind = params.getString("contained_by");
        Vec3d lo = params.getVec3d("container_min"), hi = params.getVec3d("container_max");
        Vec3d c = params.getVec3d("container_center");
        double r = params.getDouble("container_radius");
        if (kind == "box") {
            for (const char* n : {"container_center", "container_radius"})
                if (params.given(n)) params.error(n, "is for \"contained_by\": \"sphere\"");
            for (int i = 0; i < 3; ++i)
                if (!(lo[i] < hi[i]) || std::isinf(lo[i]) || std::isinf(hi[i]))
                    params.error(params.given("container_max") ? "container_max" : "container_min",
                                 "container_max must exceed container_min on every axis");
            cfg.container.lo = lo;
            cfg.container.hi = hi;
        } else if (kind == "sphere") {
            for (const char* n : {"container_min", "container_max"})
                if (params.given(n)) params.error(n, "is for \"contained_by\": \"box\"");
            if (!(r > 0) || std::isinf(r))
                params.error("container_radius", "must be positive and finite");
            if (!std::isfinite(c.x + c.y + c.z)) params.error("container_center", "must be finite");
            cfg.container.kind = im::Container::Kind::Sphere;
            cfg.container.center = c;
            cfg.container.radius = r;
        } else {
            params.error("contained_by", "must be \"box\" or \"sphere\", not \"" + kind + "\"");
        }

        std::string m = params.getString("method");
        bool given = params.given("max_gradient");
        bool hasBound = given || std::isfinite(declared);
        cfg.finder.lipschitz = given || !std::isfinite(declared) ? maxGradient : declared;
        cfg.finder.accuracy = accuracy;
        cfg.finder.step = step;
        cfg.gradientLoc = params.loc("max_gradient");
        static const std::pair<const char*, im::Method> kMethods[] = {
            {"bisection", im::Method::Bisection},
            {"sphere", im::Method::Sphere},
            {"sphere_relaxed", im::Method::SphereRelaxed},
            {"segment", im::Method::Segment},
            {"interval", im::Method::Interval},
            {"newton", im::Method::Newton},
            {"polynomial", im::Method::Polynomial},
            {"convex", im::Method::Convex}};
        cfg.finder.degree = im::polynomialDegree(cfg.tape);
        bool polynomial = cfg.finder.degree >= 1;
        bool known = m == "auto";
        cfg.finder.method = im::autoMethod(cfg.finder.degree, hasBound, cfg.finder.convex);
        for (const auto& [name, method] : kMethods) {
            if (m != name) continue;
            known = true;
            cfg.finder.method = method;
        }
        if (!known)
            params.error("method",
                         "must be \"auto\", \"interval\", \"bisection\", \"sphere\", "
                         "\"sphere_relaxed\", \"segment\", \"newton\", \"polynomial\" or "
                         "\"convex\", not \"" +
                             m + "\"");
        if (cfg.finder.method == im::Method::Polynomial && !polynomial)
            params.error("method",
                         "\"polynomial\" needs f to be a polynomial in x, y, z (+ - * "
                         "and integer powers) of degree 1 to " +
                             std::to_string(im::kMaxPolynomialDegree));
        if (cfg.finder.method == im::Method::Convex && !cfg.finder.convex)
            params.error("method",
                         "\"convex\" needs f known to be convex: the built-in superellipsoid "
                         "with both exponents at most 2");
        cfg.monitored = cfg.finder.method == im::Method::Bisection ||
                        cfg.finder.method == im::Method::Sphere ||
                        cfg.finder.method == im::Method::SphereRelaxed;
        return new Implicit(std::move(cfg));
    }

    bool isSolid() const override { return !cfg_.open; }
    bool inside(const Vec3d& p) const override {
        if (!cfg_.container.contains(p)) return false;
        return im::evaluateTape<double>(cfg_.tape, p.x, p.y, p.z) - cfg_.level < 0;
    }
    glint::Bounds3f bounds(uint32_t) const override { return cfg_.container.bounds(); }

    void reportCounters(glint::CounterSink& sink) const override {
        auto c = counters_.sum();
        const char* method = im::methodName(cfg_.finder.method);
        sink.add("implicit", method, "queries", c[kQueries]);
        sink.add("implicit", method, "f", c[kF]);
        sink.add("implicit", method, "gradient", c[kGradient]);
        sink.add("implicit", method, "interval", c[kInterval]);
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        Found f;
        if (!first(ray, tMin, tMax, &f)) return false;
        fill(f, hit);
        return true;
    }
    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        Found f;
        return first(ray, tMin, tMax, &f);
    }

  private:
    struct Found {
        Vec3d o, d;
        im::Crossing c;
        bool cap = false;
    };

    // The first crossing whose float t is in (tMin, tMax), among the ray's crossings in order:
    // the container's caps where the ray enters or leaves it inside the solid, and the roots
    // of f - threshold between. The crossings are always enumerated from the ray's origin (or
    // the container, if later), never from tMin: a search started at tMin -- the float t of
    // the crossing a CSG walk or a shadow ray just stepped to -- would find that crossing
    // again whenever its exact root lies above its rounded t, and report it twice with t a
    // rounding apart. Enumerated from a fixed start, every call finds the same crossings with
    // the same rounded t, and the one at tMin fails the t > tMin test. That costs a walk over
    // the crossings before tMin, a few per ray in CSG.
    bool first(const glint::Ray& ray, float tMin, float tMax, Found* out) const {
        im::EvalCounts counts;
        bool found = search(ray, tMin, tMax, out, &counts);
        auto& c = counters_.local();
        ++c[kQueries];
        c[kF] += counts.f;
        c[kGradient] += counts.gradient;
        c[kInterval] += counts.interval;
        return found;
    }

    bool search(const glint::Ray& ray, float tMin, float tMax, Found* out,
                im::EvalCounts* counts) const {
        Vec3d o(ray.o), d(ray.d);
        if (!(glint::dot(d, d) > 0)) return false;
        double tin, tout;
        if (!cfg_.container.clip(o, d, &tin, &tout)) return false;
        double start = std::max(tin, std::min(0.0, double(tMin)));
        if (!(start < tout)) return false;
        im::RayFunction g(cfg_.tape, cfg_.level, o, d, counts);
        out->o = o;
        out->d = d;
        // POV-Ray's max_trace: only the first crossings exist.
        int left = cfg_.maxTrace > 0 ? cfg_.maxTrace : std::numeric_limits<int>::max();
        enum class Verdict { Report, Stop, Next };
        auto consider = [&](const im::Crossing& c, bool cap) {
            if (left-- <= 0 || !(float(c.t) < tMax)) return Verdict::Stop;
            if (!(float(c.t) > tMin)) return Verdict::Next;
            out->c = c;
            out->cap = cap;
            return Verdict::Report;
        };
        if (!cfg_.open && tin >= start && g.value(tin) < 0) {
            Verdict v = consider({tin, tin, tin, false}, true);
            if (v != Verdict::Next) return v == Verdict::Report;
        }
        double a = start, b = std::min(tout, double(tMax));
        im::Crossing c;
        while (a < b && im::findCrossing(g, a, b, cfg_.finder, &c)) {
            Verdict v = consider(c, false);
            if (v != Verdict::Next) return v == Verdict::Report;
            a = c.hi;
        }
        if (!cfg_.open && tout < double(tMax) && g.value(tout) < 0)
            return consider({tout, tout, tout, true}, true) == Verdict::Report;
        return false;
    }

    void fill(const Found& f, glint::ShapeHit* hit) const {
        const im::Container& box = cfg_.container;
        Vec3d p = f.o + f.d * f.c.t;
        bool entering = !f.c.negativeBefore;
        Vec3d n;
        Vec3d err;
        if (f.cap) {
            p = box.snap(p);
            n = box.normal(p);
            // The snapped point is on the container to within a few roundings of its largest
            // coordinate (the sphere's normalisation; the box's face is exact).
            double e = glint::gammaD(8) * box.magnitude();
            err = {e, e, e};
        } else {
            using J = im::Jet<double, 3>;
            J x = J::constant(p.x), y = J::constant(p.y), z = J::constant(p.z);
            x.d[0] = y.d[1] = z.d[2] = 1;
            J v = im::evaluateTape<J>(cfg_.tape, x, y, z);
            Vec3d grad{v.d[0], v.d[1], v.d[2]};
            double gl = glint::length(grad);
            // |f| at the hit, with the rounding of its evaluation (an enclosure at the point),
            // over |grad f|: the distance to the surface to first order.
            im::Interval fp =
                im::evaluateTape<im::Interval>(cfg_.tape, p.x, p.y, p.z) - im::Interval(cfg_.level);
            double across = gl > 0 && std::isfinite(gl) ? fp.magnitude() / gl : 0;
            if (!std::isfinite(across)) across = box.extent();
            err = im::crossingError(f.c, f.d, p, across, box.extent());
            n = im::crossingNormal(grad, f.d, entering);
        }
        im::writeCrossingHit(f.c.t, p, err, n, hit);
    }

    enum Counter { kQueries, kF, kGradient, kInterval, kCounters };

    Config cfg_;
    std::unique_ptr<im::GradientMonitor> monitor_;
    glint::ThreadCounters<kCounters> counters_;
};

constexpr glint::ParamSpec kParams[] = {
    {"expression", glint::ParamType::String, "\"\"", "f(x, y, z) in POV-Ray's function syntax"},
    {"builtin", glint::ParamType::String, "\"\"",
     "or a built-in: sphere torus gyroid superellipsoid blob sdf heart barth noise"},
    {"functions", glint::ParamType::StringArray, "[]", "user functions \"name(a, b) = body\""},
    {"threshold", glint::ParamType::Float, "0", "the surface is f = threshold"},
    {"open", glint::ParamType::Bool, "false", "no caps where the solid meets the container"},
    {"max_gradient", glint::ParamType::Float, "1.1", "bound on |grad f| (POV-Ray's)"},
    {"accuracy", glint::ParamType::Float, "0.001", "length where the searches stop subdividing"},
    {"max_trace", glint::ParamType::Int, "0", "crossings reported per ray (0: all)"},
    {"method", glint::ParamType::String, "\"auto\"",
     "auto, interval, bisection, sphere, sphere_relaxed, segment, newton, polynomial or convex"},
    {"step", glint::ParamType::Float, "0.01", "sample spacing of \"newton\""},
    {"contained_by", glint::ParamType::String, "\"box\"", "\"box\" or \"sphere\""},
    {"container_min", glint::ParamType::Vec3, "[-1, -1, -1]", "the box's lower corner"},
    {"container_max", glint::ParamType::Vec3, "[1, 1, 1]", "the box's upper corner"},
    {"container_center", glint::ParamType::Vec3, "[0, 0, 0]", "the sphere's centre"},
    {"container_radius", glint::ParamType::Float, "1", "the sphere's radius"},
    {"radius", glint::ParamType::Float, "1", "builtins \"sphere\" and \"noise\""},
    {"major_radius", glint::ParamType::Float, "1", "builtin \"torus\" (about y)"},
    {"minor_radius", glint::ParamType::Float, "0.25", "builtin \"torus\""},
    {"period", glint::ParamType::Float, "1", "builtin \"gyroid\""},
    {"exponents", glint::ParamType::FloatArray, "[1, 1]",
     "builtin \"superellipsoid\": POV-Ray's e, n"},
    {"centers", glint::ParamType::Vec3Array, "[]", "builtins \"blob\" and \"sdf\": centres"},
    {"radii", glint::ParamType::FloatArray, "[]", "builtins \"blob\" and \"sdf\": radii"},
    {"strengths", glint::ParamType::FloatArray, "[]", "builtin \"blob\": strengths"},
    {"smoothness", glint::ParamType::Float, "0.25", "builtin \"sdf\": smooth-union radius"},
    {"box_centers", glint::ParamType::Vec3Array, "[]", "builtin \"sdf\": box centres"},
    {"box_half_sizes", glint::ParamType::Vec3Array, "[]", "builtin \"sdf\": box half sizes"},
    {"box_rounding", glint::ParamType::Float, "0", "builtin \"sdf\": boxes' edge radius"},
    {"capsule_starts", glint::ParamType::Vec3Array, "[]", "builtin \"sdf\": capsules' ends"},
    {"capsule_ends", glint::ParamType::Vec3Array, "[]", "builtin \"sdf\": capsules' other ends"},
    {"capsule_radii", glint::ParamType::FloatArray, "[]", "builtin \"sdf\": capsule radii"},
    {"torus_centers", glint::ParamType::Vec3Array, "[]", "builtin \"sdf\": tori (about y)"},
    {"torus_major_radii", glint::ParamType::FloatArray, "[]", "builtin \"sdf\": tori's rings"},
    {"torus_minor_radii", glint::ParamType::FloatArray, "[]", "builtin \"sdf\": tori's tubes"},
    {"amplitude", glint::ParamType::Float, "0.25", "builtin \"noise\": displacement"},
    {"frequency", glint::ParamType::Float, "4", "builtin \"noise\": noise cells per unit"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "implicit",
             "implicit surface f(p) = threshold in a container (POV-Ray's isosurface)", kParams,
             Implicit::create)
