// Isosurfaces against POV-Ray 3.7 (tools/pov-reference): functions.inc's f_rounded_box and
// f_torus, a declared function with parameters calling another, threshold, contained_by box and
// sphere, open, max_gradient. tests/unit/pov_shapes_test.cpp renders it with Glint and compares.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> right x*4/3 angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb <0.7, 0.7, 0.65> } }
#declare R = 0.8;
#declare Ball = function(x, y, z, r) { sqrt(x*x + y*y + z*z) - r }
#declare Lumpy = function { Ball(x, y, z, R) + 0.1*sin(6*x)*cos(6*z) }
isosurface {
  function { f_rounded_box(x, y, z, 0.2, 0.7, 0.5, 0.6) }
  contained_by { box { -1, 1 } }
  pigment { color rgb <0.9, 0.2, 0.1> }
  finish { phong 0.6 }
  rotate y*25 translate <-1.9, 0.5, 0.2>
}
isosurface {
  function { Lumpy(x, y, z) }
  threshold 0.05
  contained_by { sphere { 0, 1.2 } }
  max_gradient 2.5
  pigment { color rgb <0.2, 0.5, 0.9> }
  translate <0.2, 1, 0.8>
}
isosurface {
  function { f_torus(x, y, z, 0.6, 0.2) }
  contained_by { box { <-1, -0.3, -1>, <1, 0.3, 0.1> } }
  open
  pigment { color rgb <0.2, 0.8, 0.3> }
  rotate x*-30 translate <1.9, 0.7, -0.6>
}
