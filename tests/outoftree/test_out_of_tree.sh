#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs Glint into a temporary prefix, builds plugins/examples against that prefix alone
# (find_package(Glint), from a copy outside the source tree) and renders the example scene with
# the installed glint, checking pixel values of the result.
#
#   test_out_of_tree.sh BUILD_DIR SOURCE_DIR
#
# Environment: CMAKE (the cmake to use, default "cmake"), GLINT_TEST_CXX (C++ compiler for the
# example, default: CMake's choice), GLINT_TEST_KEEP_TMP=1 keeps the temporary directory.
set -euo pipefail

fail() {
    echo "test_out_of_tree: FAIL: $*" >&2
    exit 1
}
step() { echo "== $*"; }

[[ $# -eq 2 ]] || fail "usage: $0 BUILD_DIR SOURCE_DIR"
build=$(realpath "$1")
src=$(realpath "$2")
cmake=${CMAKE:-cmake}
[[ -f $build/CMakeCache.txt ]] || fail "$build is not a CMake build directory"
[[ -f $src/plugins/examples/CMakeLists.txt ]] || fail "$src has no plugins/examples"
command -v ninja >/dev/null || fail "ninja is needed to build the example"
command -v oiiotool >/dev/null || fail "oiiotool (openimageio-tools) is needed to read the EXR"

# Canonical, so that the paths glint prints (canonicalised) compare equal to ours.
tmp=$(realpath "$(mktemp -d "${TMPDIR:-/tmp}/glint-outoftree.XXXXXX")")
cleanup() {
    if [[ ${GLINT_TEST_KEEP_TMP:-0} == 1 ]]; then
        echo "test_out_of_tree: kept $tmp"
    else
        rm -rf "$tmp"
    fi
}
trap cleanup EXIT

# Nothing from the environment may point the installed glint at other plugins or configs.
unset GLINT_PLUGIN_PATH OCIO

cached() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
libdir=$(cached CMAKE_INSTALL_LIBDIR)
libdir=${libdir:-lib}
# The example is held to the same warnings as Glint itself, as errors when Glint's are.
case $(cached GLINT_WERROR | tr '[:lower:]' '[:upper:]') in
    ON | TRUE | YES | Y | 1) werror=ON ;;
    *) werror=OFF ;;
esac
prefix=$tmp/prefix
plugindir=$prefix/$libdir/glint/plugins

# --- 1. install ---------------------------------------------------------------------------
step "installing $build into $prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 ||
    { cat "$tmp/install.log" >&2; fail "cmake --install failed"; }
for f in bin/glint "$libdir/libglint.so" include/glint/glint.h include/glint/plugin.h \
    "$libdir/cmake/Glint/GlintConfig.cmake" "$libdir/cmake/Glint/GlintConfigVersion.cmake" \
    "$libdir/cmake/Glint/GlintTargets.cmake" "$libdir/cmake/Glint/GlintPlugin.cmake" \
    "$libdir/glint/plugins/glint_sphere.so" "$libdir/glint/plugins/glint_orthographic.so" \
    "$libdir/glint/plugins/glint_classic.so" "$libdir/glint/plugins/glint_oiio.so" \
    share/glint/ocio/config.ocio; do
    [[ -e $prefix/$f ]] || fail "the install tree lacks $f"
done
glint=$prefix/bin/glint
# The installed program must use the installed core library, not the build tree's.
core=$(ldd "$glint" | awk '$1 ~ /^libglint\.so/ {print $3}')
[[ -n $core ]] || fail "ldd finds no libglint for $glint"
[[ $(realpath "$core") == "$prefix/$libdir/"* ]] ||
    fail "installed glint loads its core library from $core, not from $prefix/$libdir"

# --- 2. build the example against the prefix, from outside the source tree -----------------
# A copy, so that nothing in the example can reach into the source tree by a relative path.
exsrc=$tmp/example-src
ex=$tmp/example-build
cp -r "$src/plugins/examples" "$exsrc"
step "configuring the example against $prefix"
cxx_arg=()
[[ -n ${GLINT_TEST_CXX:-} ]] && cxx_arg=("-DCMAKE_CXX_COMPILER=$GLINT_TEST_CXX")
"$cmake" -S "$exsrc" -B "$ex" -G Ninja "-DCMAKE_PREFIX_PATH=$prefix" "${cxx_arg[@]}" \
    -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "-DGLINT_WERROR=$werror" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF \
    >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; fail "configuring the example failed"; }
glint_dir=$(sed -n 's/^Glint_DIR:[A-Z]*=//p' "$ex/CMakeCache.txt")
[[ $glint_dir == "$prefix/$libdir/cmake/Glint" ]] ||
    fail "find_package(Glint) found '$glint_dir', not the installed package in $prefix"
step "building the example"
"$cmake" --build "$ex" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; fail "building the example failed"; }
plugin=$ex/glint_normals.so
[[ -f $plugin ]] || fail "the example build did not produce $plugin"
# Include paths and the headers the compiler actually read: the SDK must come from the prefix.
grep -q -- "$prefix/include" "$ex/compile_commands.json" ||
    fail "the example is not compiled with $prefix/include on its include path"
if grep -q -- "$src/renderer" "$ex/compile_commands.json"; then
    fail "the example's compile command names the source tree ($src/renderer)"
fi
# glint_add_plugin gives an out-of-tree plugin the installed Glint::warnings.
for flag in -Wall -Wextra -Wshadow -Wmissing-declarations; do
    grep -q -- " $flag " "$ex/compile_commands.json" ||
        fail "the example is not compiled with Glint's warning flags (no $flag): Glint::warnings"
done
if [[ $werror == ON ]] && ! grep -q -- " -Werror " "$ex/compile_commands.json"; then
    fail "GLINT_WERROR=ON, but the example is not compiled with -Werror"
fi
deps=$(ninja -C "$ex" -t deps)
grep -q "$prefix/include/glint/glint.h" <<<"$deps" ||
    fail "the example did not read glint/glint.h from $prefix/include; headers read:"$'\n'"$deps"
if grep -E -q "$src/renderer|$build/" <<<"$deps"; then
    fail "the example read headers from the source or build tree:"$'\n'"$deps"
fi

# --- 3. the installed glint lists the example and its own installed plugins ----------------
step "listing plugins"
"$glint" plugins --plugin-path "$ex" >"$tmp/plugins.txt" 2>"$tmp/plugins.err" ||
    { cat "$tmp/plugins.txt" "$tmp/plugins.err" >&2; fail "glint plugins failed"; }
cat "$tmp/plugins.txt"
[[ -s $tmp/plugins.err ]] && { echo "glint plugins reported:" >&2; cat "$tmp/plugins.err" >&2; }
type_file() { awk -v t="$1" '$2 == t {print $NF; exit}' "$tmp/plugins.txt"; }
[[ $(type_file normals) == "$plugin" ]] ||
    fail "glint plugins does not list 'normals' from $plugin (got '$(type_file normals)')"
for t in sphere orthographic classic oiio whitted; do
    f=$(type_file "$t")
    [[ -n $f ]] || fail "the installed glint does not find its plugin '$t'"
    [[ $f == "$plugindir/"* ]] || fail "'$t' comes from $f, not from the install tree $plugindir"
done
# Every type other than the example comes from the prefix (the build tree is only a fallback).
awk 'NR > 1 && NF == 0 {exit} NR > 1 {print $2, $NF}' "$tmp/plugins.txt" |
    while read -r t f; do
        [[ $t == normals || $t == matte || $f == "$plugindir/"* ]] || fail "'$t' comes from $f, not from $plugindir"
    done
search=$(sed -n '/^search path:/,$p' "$tmp/plugins.txt")
pos_prefix=$(grep -n -x -F "  $plugindir" <<<"$search" | cut -d: -f1 | head -1)
[[ -n $pos_prefix ]] || fail "$plugindir is not on the installed glint's search path"
pos_build=$(grep -n -x -F "  $build/$libdir/glint/plugins" <<<"$search" | cut -d: -f1 | head -1)
[[ -z $pos_build || $pos_prefix -lt $pos_build ]] ||
    fail "the build tree's plugins are searched before the installed ones"

# --- 4. render the example scene with the installed glint ----------------------------------
# Pixel (X, Y) of FILE as "R G B A", from oiiotool's dump of the whole image in FILE.txt.
pixel() {
    awk -v key="Pixel ($2, $3):" 'index($0, key) {sub(/.*\):/, ""); print $1, $2, $3, $4; exit}' "$1.txt"
}
# expect FILE X Y R G B A WHAT: the pixel equals RGBA within 1e-3; A "-" does not check alpha.
expect() {
    local got
    got=$(pixel "$1" "$2" "$3")
    [[ -n $got ]] || fail "no pixel ($2, $3) in the dump of the image"
    awk -v got="$got" -v want="$4 $5 $6 $7" 'BEGIN {
        split(got, g, " "); split(want, w, " ");
        for (i = 1; i <= 4; ++i) { if (w[i] == "-") continue; d = g[i] - w[i]; if (d < 0) d = -d; if (d > 1e-3) exit 1 }
    }' || fail "$8: pixel ($2, $3) is ($got), expected ($4 $5 $6 $7)"
    echo "   pixel ($2, $3) = ($got) ok: $8"
}
render() {  # render SCENE OUT.exr
    "$glint" render "$1" -o "$2" --plugin-path "$ex" --quiet --stats "$2.stats.json" \
        >"$tmp/render.log" 2>&1 || { cat "$tmp/render.log" >&2; fail "glint render $1 failed"; }
    [[ -f $2 ]] || fail "glint render did not write $2"
    oiiotool --dumpdata "$2" >"$2.txt" || fail "oiiotool cannot read $2"
}

step "rendering $src/plugins/examples/scene.json"
out=$tmp/normals.exr
render "$src/plugins/examples/scene.json" "$out"
grep -q "65 x   65, 4 channel, float openexr" "$out.txt" || fail "unexpected image: $(head -1 "$out.txt")"
# scene.json: 65x65, orthographic camera at z = 5 looking down -z, view height 2.5, a unit
# sphere at the origin, background (0.2, 0.3, 0.4). Pixel (i, j) is traced through
#   x = (2 (i + 0.5) / 65 - 1) * 1.25,  y = (1 - 2 (j + 0.5) / 65) * 1.25,
# and hits the sphere where the normal is (x, y, sqrt(1 - x^2 - y^2)), colour 0.5 (n + 1).
expect "$out" 32 32 0.5 0.5 1.0 1 "centre of the sphere, normal +z"
# Pixel 48: x = 0.615385 (right of centre), n.z = 0.788227. Pixel row 16: y = +0.615385 (up).
expect "$out" 48 32 0.807692 0.5 0.894114 1 "right of centre, normal +x side"
expect "$out" 32 16 0.5 0.807692 0.894114 1 "above centre, normal +y side"
# Alpha of a miss is the core's business (coverage, or opaque over a coloured background).
for c in "0 0" "64 0" "0 64" "64 64"; do
    # shellcheck disable=SC2086
    expect "$out" $c 0.2 0.3 0.4 - "corner misses the sphere: background"
done
grep -q '"camera": 4225,' "$out.stats.json" ||
    fail "expected 4225 camera rays counted (65 x 65, 1 spp): $(grep -A1 '"rays"' "$out.stats.json")"
grep -q '"integrator": "normals"' "$out.stats.json" || fail "the render did not use 'normals'"

step "the scale parameter"
sed 's/"integrator": {"type": "normals"}/"integrator": {"type": "normals", "scale": 0.5}/' \
    "$src/plugins/examples/scene.json" >"$tmp/scaled.json"
grep -q '"scale": 0.5' "$tmp/scaled.json" || fail "could not derive a scene with scale 0.5"
render "$tmp/scaled.json" "$tmp/scaled.exr"
expect "$tmp/scaled.exr" 32 32 0.25 0.25 0.5 1 "scale 0.5 halves the colour"
expect "$tmp/scaled.exr" 0 0 0.2 0.3 0.4 - "scale leaves the background alone"

sed 's/"integrator": {"type": "normals"}/"integrator": {"type": "normals", "scale": -1}/' \
    "$src/plugins/examples/scene.json" >"$tmp/bad.json"
if "$glint" render "$tmp/bad.json" -o "$tmp/bad.exr" --plugin-path "$ex" --quiet \
    >"$tmp/bad.log" 2>&1; then
    fail "scale -1 was accepted"
fi
grep -q "scale.*must be >= 0" "$tmp/bad.log" ||
    fail "scale -1 did not give the parameter's error: $(cat "$tmp/bad.log")"
grep -q "bad.json:" "$tmp/bad.log" || fail "the scale error has no file location: $(cat "$tmp/bad.log")"
echo "   scale -1 refused: $(head -1 "$tmp/bad.log")"

step "the example material under both integrators"
[[ -f $ex/glint_matte.so ]] || fail "the example build did not produce glint_matte.so"
render "$src/plugins/examples/matte.json" "$tmp/matte.exr"
expect "$tmp/matte.exr" 32 32 0.25 0.5 0.75 1 "Whitted: the classic finish's Lambert term"
sed 's/"integrator": {"type": "whitted"}/"integrator": {"type": "path", "max_depth": 1}/' \
    "$src/plugins/examples/matte.json" >"$tmp/matte-path.json"
grep -q '"type": "path"' "$tmp/matte-path.json" || fail "could not derive the path-traced scene"
render "$tmp/matte-path.json" "$tmp/matte-path.exr"
expect "$tmp/matte-path.exr" 32 32 0.25 0.5 0.75 1 "path tracer: the BSDF under the point light"

echo "test_out_of_tree: PASS"
