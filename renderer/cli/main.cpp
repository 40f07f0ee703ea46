// SPDX-License-Identifier: Apache-2.0
// The glint command line: render a scene, merge a split render, list plugins, describe a
// plugin type.
#include "cli/args.h"
#include "cli/info.h"
#include "host/plugin_host.h"
#include "scene/scene.h"

#include <glint/memory.h>
#include <glint/plugin.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace {

using glint::cli::Args;
using glint::cli::kExitInputError;
using glint::cli::kExitUsage;
using glint::cli::UsageError;

const char* kUsage = R"(usage:
  glint render SCENE [-o OUT] [--spp N] [--threads N] [--resolution WxH] [--seed S]
                     [--integrator TYPE] [--render-space camera|world] [--stats FILE.json]
                     [--camera NAME|INDEX] [--allow-external-files]
                     [--one-sided-emission] [--no-default-environment]
                     [--include-path DIR]... [--strict] [--pov-limit NAME=N]...
                     [--plugin-path DIRS] [--quiet]
                     [--time-limit SECONDS] [--checkpoint FILE] [--checkpoint-every SECONDS]
                     [--resume FILE] [--crop X0,Y0,X1,Y1] [--samples A:B]
                     [--max-memory SIZE]
  glint merge PARTS... -o OUT.exr [--checkpoint FILE] [--max-memory SIZE]
  glint info SCENE [--camera NAME|INDEX] [--allow-external-files] [--plugin-path DIRS]
  glint plugins [--plugin-path DIRS]
  glint describe TYPE [--plugin-path DIRS]
  glint --version | --help

DIRS is a colon-separated list of plugin directories or files, searched before
$GLINT_PLUGIN_PATH, the installed plugins and the build tree's.
--camera picks one of a glTF file's cameras; --allow-external-files lets a glTF
file read files outside its folder; --one-sided-emission makes a glTF file's
emissive materials emit along their normal only (as Mitsuba's emitters do);
--no-default-environment leaves a glTF file without punctual lights unlit but
for its emissive materials (else a white environment lights it).
--include-path adds a folder to a POV-Ray scene's #include search (after the
scene's folder and POV-Ray's include folder); --strict makes a POV-Ray feature
Glint does not render an error instead of a warning. --pov-limit raises (or
lowers) a bound on a POV-Ray scene's parsing, NAME one of iterations (#while and
#for passes, 1000000), tokens (tokens read, 100000000), objects (object nodes
made, 1000000), string (characters in a string, 1048576) and array (elements in
an array, 1000000); a scene past one is an error naming it.

SIGINT, SIGTERM or --time-limit (seconds of rendering) stop a render within a
second: it writes OUT's name with .partial.exr (the samples so far, their count
per pixel in channel spp) and the --checkpoint, and exits with status 3. A
second signal exits at once (status 128 + signal) without touching any output.
--checkpoint-every writes the checkpoint that often; --resume continues one
(and checkpoints to it unless --checkpoint says otherwise), bit-identical to a
render never stopped. --crop renders pixels [X0,X1) x [Y0,Y1), --samples the
sample indices [A,B) of every pixel; their finished checkpoints are the PARTS
'glint merge' joins into the frame one render would have made, bit for bit.
--max-memory SIZE (4G, 512M, 1.5G; K, M, G, T are powers of 1024; a bare number
is bytes; default 3/4 of physical memory) bounds the image buffers (film,
AOVs, checkpoints, output conversion), the texture cache (a quarter of it at
most) and every mesh, array and refinement a scene declares: what would not
fit is refused before it is allocated, naming the key and the bytes it needs.
Exit status: 0 done, 1 internal error, 2 bad usage or input, 3 stopped early.
)";

double parseSeconds(const std::string& flag, const std::string& text) {
    double value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !(value > 0) || value > 1e9)
        throw UsageError{flag + " needs a positive number of seconds, not '" + text + "'"};
    return value;
}

/// "A,B,C,D" or "A:B" as numbers, or a usage error naming the flag.
std::vector<uint32_t> parseList(const std::string& flag, const std::string& text, char sep,
                                size_t count, const char* form) {
    const std::string bad = flag + " needs " + form + ", not '" + text + "'";
    std::vector<uint32_t> values;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, sep)) {
        uint32_t v = 0;
        auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
        if (ec != std::errc() || ptr != item.data() + item.size() || item.empty())
            throw UsageError{bad};
        values.push_back(v);
    }
    if (values.size() != count || text.back() == sep) throw UsageError{bad};
    return values;
}

/// "4G", "512M", "1.5G", "64MiB", "1048576": bytes, K/M/G/T being powers of 1024.
uint64_t parseMemorySize(const std::string& flag, const std::string& text) {
    const std::string bad =
        flag + " needs a size such as 4G or 512M (at least 1M), not '" + text + "'";
    double value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr == text.data()) throw UsageError{bad};
    std::string unit(ptr, text.data() + text.size());
    for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (unit.ends_with("IB"))
        unit.resize(unit.size() - 2);
    else if (unit.size() > 1 && unit.ends_with("B"))
        unit.pop_back();
    int power = 0;
    if (!unit.empty()) {
        const size_t at = std::string_view("KMGT").find(unit);
        if (unit.size() != 1 || at == std::string_view::npos) throw UsageError{bad};
        power = int(at) + 1;
    }
    const double bytes = value * std::pow(1024.0, double(power));
    // At least a mebibyte: less is a typo for a bigger unit; at most 2^60, an exbibyte.
    if (!(bytes >= double(1 << 20)) || bytes > std::ldexp(1.0, 60)) throw UsageError{bad};
    return uint64_t(bytes);
}

template <typename T>
T parseNumber(const std::string& flag, const std::string& text, T lo, T hi) {
    T value{};
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || value < lo || value > hi)
        throw UsageError{flag + " needs a whole number from " + std::to_string(lo) + " to " +
                         std::to_string(hi) + ", not '" + text + "'"};
    return value;
}

Args parseArgs(int argc, char** argv) {
    Args a;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) throw UsageError{"no command given"};
    a.command = args[0];
    for (size_t i = 1; i < args.size(); ++i) {
        const std::string& arg = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) throw UsageError{arg + " needs a value"};
            return args[++i];
        };
        if (arg == "-o" || arg == "--output") {
            a.output = value();
        } else if (arg == "--spp") {
            a.overrides.spp = parseNumber<int>(arg, value(), 1, 1 << 20);
        } else if (arg == "--threads") {
            a.overrides.threads = parseNumber<int>(arg, value(), 1, 4096);
        } else if (arg == "--seed") {
            a.overrides.seed = parseNumber<uint64_t>(arg, value(), 0, UINT32_MAX);
        } else if (arg == "--resolution") {
            std::string v = value();
            size_t x = v.find('x');
            if (x == std::string::npos) throw UsageError{"--resolution needs WxH, e.g. 640x480"};
            a.overrides.width = parseNumber<int>("--resolution width", v.substr(0, x), 1, 65536);
            a.overrides.height = parseNumber<int>("--resolution height", v.substr(x + 1), 1, 65536);
        } else if (arg == "--integrator") {
            a.overrides.integrator = value();
        } else if (arg == "--render-space") {
            std::string v = value();
            if (v == "camera")
                a.overrides.renderSpace = glint::RenderSpace::Camera;
            else if (v == "world")
                a.overrides.renderSpace = glint::RenderSpace::World;
            else
                throw UsageError{"--render-space needs camera or world, not '" + v + "'"};
        } else if (arg == "--camera") {
            a.overrides.camera = value();
        } else if (arg == "--allow-external-files") {
            a.overrides.allowExternalFiles = true;
        } else if (arg == "--one-sided-emission") {
            a.overrides.oneSidedEmission = true;
        } else if (arg == "--no-default-environment") {
            a.overrides.defaultEnvironment = false;
        } else if (arg == "--include-path") {
            a.overrides.includePaths.push_back(value());
        } else if (arg == "--strict") {
            a.overrides.strict = true;
        } else if (arg == "--pov-limit") {
            std::string v = value();
            size_t eq = v.find('=');
            glint::PovLimits& l = a.overrides.povLimits;
            const std::pair<const char*, uint64_t*> kNames[] = {{"iterations", &l.iterations},
                                                                {"tokens", &l.tokens},
                                                                {"objects", &l.objects},
                                                                {"string", &l.string},
                                                                {"array", &l.array}};
            uint64_t* target = nullptr;
            for (const auto& [name, field] : kNames)
                if (eq != std::string::npos && v.compare(0, eq, name) == 0 &&
                    std::strlen(name) == eq)
                    target = field;
            if (!target)
                throw UsageError{
                    "--pov-limit needs NAME=N with NAME one of iterations, tokens, "
                    "objects, string, array; not '" +
                    v + "'"};
            *target = parseNumber<uint64_t>("--pov-limit " + v.substr(0, eq), v.substr(eq + 1), 1,
                                            UINT64_MAX / 2);
        } else if (arg == "--time-limit") {
            a.timeLimit = parseSeconds(arg, value());
        } else if (arg == "--checkpoint") {
            a.checkpoint = value();
        } else if (arg == "--checkpoint-every") {
            a.checkpointEvery = parseSeconds(arg, value());
        } else if (arg == "--resume") {
            a.resume = value();
        } else if (arg == "--crop") {
            std::vector<uint32_t> v = parseList(arg, value(), ',', 4, "X0,Y0,X1,Y1");
            a.crop = glint::PixelWindow{int(v[0]), int(v[1]), int(v[2]), int(v[3])};
        } else if (arg == "--samples") {
            std::vector<uint32_t> v = parseList(arg, value(), ':', 2, "A:B");
            a.samples = std::pair(v[0], v[1]);
        } else if (arg == "--max-memory") {
            a.maxMemory = parseMemorySize(arg, value());
        } else if (arg == "--stats") {
            a.stats = value();
        } else if (arg == "--plugin-path") {
            std::stringstream ss(value());
            std::string item;
            while (std::getline(ss, item, ':'))
                if (!item.empty()) a.pluginPaths.push_back(item);
        } else if (arg == "--quiet" || arg == "-q") {
            a.quiet = true;
        } else if (arg.starts_with("-") && arg.size() > 1) {
            throw UsageError{"unknown option '" + arg + "'"};
        } else {
            a.positional.push_back(arg);
        }
    }
    return a;
}

// Plugins refused on the search path (another ABI, not loadable) are listed in full by
// `glint plugins`; other commands mention them in one warning line, so that a stale plugin
// never buries a scene error.
void reportRefused(const glint::PluginHost& host, bool verbose) {
    if (host.refused().empty()) return;
    if (verbose) {
        for (const std::string& e : host.refused())
            std::fprintf(stderr, "warning: %s\n", e.c_str());
    } else {
        std::fprintf(stderr, "glint: warning: %zu plugin(s) refused; 'glint plugins' lists why\n",
                     host.refused().size());
    }
}

int cmdPlugins(const Args& a) {
    glint::PluginHost host;
    host.discover(a.pluginPaths);
    reportRefused(host, false);
    size_t typeWidth = 4, docWidth = 11;
    for (const glint::RegisteredType& t : host.types()) {
        typeWidth = std::max(typeWidth, std::strlen(t.name));
        docWidth = std::max(docWidth, std::strlen(t.doc ? t.doc : ""));
    }
    int tw = int(typeWidth), dw = int(docWidth);
    std::printf("%-10s  %-*s  %-*s  %s\n", "KIND", tw, "TYPE", dw, "DESCRIPTION", "PLUGIN");
    for (int k = 0; k < int(glint::kKindCount); ++k)
        for (const glint::RegisteredType& t : host.types())
            if (int(t.kind) == k)
                std::printf("%-10s  %-*s  %-*s  %s\n", glint::kindName(t.kind), tw, t.name, dw,
                            t.doc ? t.doc : "", t.pluginFile.c_str());
    std::printf("\nsearch path:\n");
    for (const std::string& d : host.directories()) std::printf("  %s\n", d.c_str());
    return 0;
}

int cmdDescribe(const Args& a) {
    if (a.positional.size() != 1) throw UsageError{"describe needs one TYPE"};
    glint::PluginHost host;
    host.discover(a.pluginPaths);
    reportRefused(host, false);
    const glint::RegisteredType* t = host.find(a.positional[0]);
    if (!t) {
        std::fprintf(stderr,
                     "glint: error: no plugin registers a type '%s' (see 'glint plugins')\n",
                     a.positional[0].c_str());
        return kExitInputError;
    }
    std::printf("%s (%s) — %s\nplugin: %s %s (%s)\n\n", t->name, glint::kindName(t->kind),
                t->doc ? t->doc : "", t->pluginName.c_str(), t->pluginVersion.c_str(),
                t->pluginFile.c_str());
    std::printf("%-18s %-10s %-22s %s\n", "PARAMETER", "TYPE", "DEFAULT", "DESCRIPTION");
    for (const glint::ParamSpec& p : t->params) {
        std::printf("%-18s %-10s %-22s %s\n", p.name, glint::paramTypeName(p.type),
                    p.defaultJson ? p.defaultJson : "(required)", p.doc ? p.doc : "");
    }
    return 0;
}

int cmdInfo(const Args& a) {
    if (a.positional.size() != 1) throw UsageError{"info needs exactly one SCENE file"};
    glint::PluginHost host;
    host.discover(a.pluginPaths);
    reportRefused(host, false);
    glint::printSceneInfo(a.positional[0], host, a.overrides, stdout);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        Args a = parseArgs(argc, argv);
        if (a.command == "--help" || a.command == "-h" || a.command == "help") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (a.command == "--version") {
            std::printf("glint %s (plugin ABI %d.%d)\n", GLINT_VERSION_STRING, GLINT_ABI_MAJOR,
                        GLINT_ABI_MINOR);
            return 0;
        }
        // Before any scene is read: its meshes and arrays are held to the budget as they load.
        if (a.maxMemory) glint::setMemoryBudget(*a.maxMemory);
        if (a.command == "render") return glint::cli::cmdRender(a);
        if (a.command == "merge") return glint::cli::cmdMerge(a);
        if (a.command == "plugins") return cmdPlugins(a);
        if (a.command == "describe") return cmdDescribe(a);
        if (a.command == "info") return cmdInfo(a);
        throw UsageError{"unknown command '" + a.command + "'"};
    } catch (const UsageError& e) {
        std::fprintf(stderr, "glint: error: %s (see 'glint --help')\n", e.message.c_str());
        return kExitUsage;
    } catch (const glint::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitInputError;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint: error: %s\n", e.what());
        return 1;
    }
}
