# SPDX-License-Identifier: Apache-2.0
# glint_bench: the Whitted integrator against bare Embree on the same rays, and the 2-thread
# speed-up, measured side by side in one run. tools/bench runs it in full; ctest runs a smoke test.
if(NOT GLINT_BUILD_BENCHMARKS)
  return()
endif()

# The benchmarks load the build tree's plugins: build them first.
get_property(glint_bench_plugins DIRECTORY ${PROJECT_SOURCE_DIR}/plugins PROPERTY BUILDSYSTEM_TARGETS)

# glint_add_engine_bench(NAME SOURCE): a benchmark program on the engine and the build tree's
# plugins, told where they are (GLINT_BENCH_PLUGIN_DIR, GLINT_BENCH_SOURCE_DIR).
function(glint_add_engine_bench name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
  target_link_libraries(${name} PRIVATE glint_engine embree TBB::tbb Glint::warnings)
  target_compile_definitions(${name} PRIVATE
    GLINT_BENCH_PLUGIN_DIR="${CMAKE_BINARY_DIR}/${GLINT_PLUGIN_SUBDIR}"
    GLINT_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} ${glint_bench_plugins})
endfunction()

glint_add_engine_bench(glint_bench glint_bench.cpp)
glint_add_engine_bench(glint_bench_spheres sphere_bench.cpp)
add_test(NAME tools.bench_spheres_smoke
  COMMAND bash -c [[
    out=$("$1" --smoke) || { echo "$out"; exit 1; }
    echo "$out"
    grep -Eq "^ratios: native / analytic = [0-9.]+, mesh / analytic = [0-9.]+" <<<"$out"
  ]] bench_spheres_smoke $<TARGET_FILE:glint_bench_spheres>)
set_tests_properties(tools.bench_spheres_smoke PROPERTIES TIMEOUT 120 LABELS tool)

# Tool test: the smoke mode must exit 0 and print the table row of each scene and both verdicts.
add_test(NAME tools.bench_smoke
  COMMAND bash -c [[
    out=$("$1" --smoke) || { echo "$out"; echo "glint_bench --smoke failed" >&2; exit 1; }
    echo "$out"
    num='[0-9]+\.[0-9]+'
    grep -Eq "^default \(64x48, [0-9]+ spp\) +$num +$num +$num +$num +$num +$num *$" <<<"$out" &&
    grep -Eq "^[0-9]+ spheres \+ [0-9.e+-]+M-tri mesh \(64x48, [0-9]+ spp\) +$num +$num +$num +$num +$num +$num *$" <<<"$out" &&
    grep -Eq "^ratio >= 0\.5: (yes|no)" <<<"$out" &&
    grep -Eq "^speed-up >= 1\.8: (yes|no)" <<<"$out" || { echo "missing result lines" >&2; exit 1; }
  ]] bench_smoke $<TARGET_FILE:glint_bench>)
set_tests_properties(tools.bench_smoke PROPERTIES TIMEOUT 120 LABELS tool)

# glint_bench_bezier: the bicubic_patch methods on the teapot, speed against accuracy (the data
# of tools/chart-bezier); it reads the patch numerics (plugins/shapes/bezier) for its reference.
add_executable(glint_bench_bezier bezier_bench.cpp)
target_include_directories(glint_bench_bezier PRIVATE ${PROJECT_SOURCE_DIR}/renderer
                                                      ${PROJECT_SOURCE_DIR}/plugins/shapes
                                                      ${PROJECT_SOURCE_DIR}/tests/stability)
target_link_libraries(glint_bench_bezier PRIVATE glint_engine embree TBB::tbb
                      nlohmann_json::nlohmann_json Glint::warnings)
target_compile_definitions(glint_bench_bezier PRIVATE
  GLINT_BENCH_PLUGIN_DIR="${CMAKE_BINARY_DIR}/${GLINT_PLUGIN_SUBDIR}"
  GLINT_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(glint_bench_bezier ${glint_bench_plugins})
# The failure maps too: one letter per ray of the grid, tallies that match the letters,
# clipping and Newton right on every ray of every case (the failure map asserts both exact
# there; the 96 rows put fold rays on Newton's cells' shared edges, whose roots Newton lost
# before newton.h kept them: 2 of these rays), and the 64 x 64
# tessellation failing on the flatly
# grazing saddle, so that a comparison that calls everything right fails here.
add_test(NAME tools.bench_bezier_smoke
  COMMAND bash -c [[
    dir=$(mktemp -d) && trap 'rm -rf "$dir"' EXIT
    out=$("$1" --smoke --maps "$dir/maps.csv" --map-size 24x96) || { echo "$out"; exit 1; }
    echo "$out"
    num='[0-9.e+-]+'
    grep -Eq "^newton +0 +[0-9]+ +[0-9]+ +$num +0 +0 +0 " <<<"$out" &&
    grep -Eq "^clipping +0 +[0-9]+ +[0-9]+ +$num +0 +0 +0 " <<<"$out" &&
    grep -Eq "^tessellate 0.01 +[0-9]+ +[0-9]+ +[0-9]+ +$num " <<<"$out" || exit 1
    [ "$(head -1 "$dir/maps.csv")" = "case,method,grid,width,height,rays,right,missed,wrong,false_hit,outcomes" ] ||
      { echo "bad maps header"; exit 1; }
    awk -F, 'NR == 1 { next } {
      # "case",method,"grid",width,height,rays,right,missed,wrong,false_hit,outcomes
      split($0, q, "\"")
      method = q[3]; gsub(/,/, "", method)
      split(q[5], f, ",")
      letters = f[9]
      if (length(letters) != f[2] * f[3] || f[4] != f[2] * f[3] || letters ~ /[^hemwf]/) { print "map " NR ": bad outcomes"; bad = 1 }
      m = gsub(/m/, "m", letters); x = gsub(/w/, "w", letters); ff = gsub(/f/, "f", letters)
      if (m != f[6] || x != f[7] || ff != f[8] || f[5] + m + x + ff != f[4]) { print "map " NR ": tallies disagree"; bad = 1 }
      if ((method == "clipping" || method == "newton") && m + x + ff != 0) { print "map " NR ": " method " fails " q[2]; bad = 1 }
      if (method ~ /^tessellate/ && q[2] ~ /1e-6/ && m + x + ff == 0) { print "map " NR ": tessellation exact on grazing rays"; bad = 1 }
      rows++
    } END { if (rows != 12) { print rows " maps"; bad = 1 } exit bad }' "$dir/maps.csv"
  ]] bench_bezier_smoke $<TARGET_FILE:glint_bench_bezier>)
set_tests_properties(tools.bench_bezier_smoke PROPERTIES TIMEOUT 300 LABELS tool)

# glint_bench_implicit: the implicit surface's root finders on each surface, speed against
# accuracy, and the failure maps' per-ray outcomes (the data of tools/chart-implicit). Its
# numerics are header-only (plugins/shapes/implicit) and its cases are the failure map's
# (tests/stability/implicit_cases.h): it links only POV-Ray's noise (f_noise3d).
add_executable(glint_bench_implicit implicit_bench.cpp)
target_include_directories(glint_bench_implicit PRIVATE ${PROJECT_SOURCE_DIR}/renderer/include
                                                        ${PROJECT_SOURCE_DIR}/plugins/shapes
                                                        ${PROJECT_SOURCE_DIR}/tests/stability)
target_link_libraries(glint_bench_implicit PRIVATE glint_povray_noise Glint::warnings)
# Its CSVs must be well formed, and its comparison must work: intervals agree with the
# separately computed interval reference on every ray, and on the easy sphere (a distance
# function with its exact bound) every method does, so a broken comparison fails here.
add_test(NAME tools.bench_implicit_smoke
  COMMAND bash -c [[
    dir=$(mktemp -d) && trap 'rm -rf "$dir"' EXIT
    "$1" --smoke --csv "$dir/chart.csv" --maps "$dir/maps.csv" || exit 1
    header='surface,method,resolves_to,rays,us_per_ray,f_per_ray,gradient_per_ray,interval_per_ray,evals_per_ray,missed,wrong,extra,failure_rate,mean_error,max_error'
    [ "$(head -1 "$dir/chart.csv")" = "$header" ] || { echo "bad chart header"; exit 1; }
    awk -F, 'NR > 1 {
      rows++
      if (NF != 15) { print "row " NR ": " NF " fields"; bad = 1 }
      for (i = 4; i <= 15; i++) if ($i !~ /^[0-9.e+-]+$/) { print "row " NR ": field " i " is " $i; bad = 1 }
      if ($4 < 1) { print "row " NR ": no rays"; bad = 1 }
      fails = $10 + $11 + $12
      if ($2 == "interval" && fails != 0) { print "interval disagrees with itself on " $1; bad = 1 }
      if ($1 == "sphere distance") { sphere++; if (fails != 0) { print $2 " fails the easy sphere"; bad = 1 } }
      if ($2 == "auto") autos++
      poly += ($2 == "polynomial")
      convex += ($2 == "convex")
      if ($2 == "convex" && fails != 0) { print "convex fails the " $1; bad = 1 }
    } END {
      # 8 surfaces, 7 methods each (auto included), the polynomial one on the heart and the
      # sextic, and the convex one on the superellipsoid.
      if (rows != 59 || sphere != 7 || autos != 8 || poly != 2 || convex != 1) { print "rows " rows ", sphere " sphere ", auto " autos ", polynomial " poly ", convex " convex; bad = 1 }
      exit bad
    }' "$dir/chart.csv" || exit 1
    # The maps: one letter per ray of the grid, tallies that match the letters.
    awk -F, 'NR == 1 { next } {
      # "case",method,"grid",width,height,rays,right,missed,wrong,false_hit,outcomes
      split($0, q, "\"")
      method = q[3]; gsub(/,/, "", method)
      split(q[5], f, ",")
      letters = f[9]
      if (length(letters) != f[2] * f[3] || letters ~ /[^hemwf]/) { print "map " NR ": bad outcomes"; bad = 1 }
      m = gsub(/m/, "m", letters); x = gsub(/w/, "w", letters); ff = gsub(/f/, "f", letters)
      if (m != f[6] || x != f[7] || ff != f[8]) { print "map " NR ": tallies disagree"; bad = 1 }
      if (method == "interval" && m + x + ff != 0) { print "map " NR ": interval disagrees with itself"; bad = 1 }
      rows++
    } END { if (rows != 57) { print rows " maps"; bad = 1 } exit bad }' "$dir/maps.csv"
  ]] bench_implicit_smoke $<TARGET_FILE:glint_bench_implicit>)
set_tests_properties(tools.bench_implicit_smoke PROPERTIES TIMEOUT 120 LABELS tool)

# glint_bench_subdiv: the subdiv shape's methods and rates against its exact limit surface (the
# data of tools/chart-subdiv). The smoke run must give every row, the limit method must agree
# with itself exactly, "auto" must take less of Embree's memory far from the camera than near it
# on every cage (or the same uniform level both times, as on the triangle dome at the smoke's 48x36
# pixels), and keep every pixel within its 0.5 px target on every cage (the open prism's too,
# since Embree keeps its hole a face as OpenSubdiv does: SubdivBoundary.*).
glint_add_engine_bench(glint_bench_subdiv subdiv_bench.cpp)
target_include_directories(glint_bench_subdiv PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)  # subdiv_cages.h
add_test(NAME tools.bench_subdiv_smoke
  COMMAND bash -c [[
    dir=$(mktemp -d) && trap 'rm -rf "$dir"' EXIT
    "$1" --smoke --csv "$dir/chart.csv" || exit 1
    header='cage,distance,method,setting,rays,render_seconds,build_seconds,accelerator_bytes,mean_pixel_error,max_pixel_error,mean_normal_degrees,max_normal_degrees,silhouette_mismatch'
    [ "$(head -1 "$dir/chart.csv")" = "$header" ] || { echo "bad chart header"; exit 1; }
    awk -F, 'NR > 1 {
      rows++
      if (NF != 13) { print "row " NR ": " NF " fields"; bad = 1 }
      if ($3 == "limit" && ($10 != 0 || $13 != 0)) { print "limit row " NR " differs from itself"; bad = 1 }
      if ($3 == "auto") {
        if ($10 >= 0.5) { print $1 " at " $2 ": auto is " $10 " px off"; bad = 1 }
        bytes[$1 "," $2] = $8
        way[$1 "," $2] = $4
      }
    } END {
      if (rows != 64) { print rows " rows"; bad = 1 }
      for (k in bytes) {
        split(k, p, ",")
        near = p[1] ",4"
        same = way[k] == way[near] && way[k] ~ /osd level/
        if (p[2] == 24 && (bytes[k] > bytes[near] || (bytes[k] == bytes[near] && !same))) {
          print p[1] ": far auto not cheaper"; bad = 1
        }
      }
      exit bad
    }' "$dir/chart.csv"
  ]] bench_subdiv_smoke $<TARGET_FILE:glint_bench_subdiv>)
set_tests_properties(tools.bench_subdiv_smoke PROPERTIES TIMEOUT 120 LABELS tool)
