// A small scene rendered by POV-Ray 3.7 into reference.exr (tools/pov-reference): opaque
// surfaces under the classic finish, CSG, a spotlight, a mirror and the language's loops and
// macros. tests/unit/pov_import_test.cpp renders it with Glint and compares.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
#include "colors.inc"
camera { location <0, 2.2, -6.5> look_at <0, 0.8, 0> right x*4/3 angle 50 }
light_source { <-5, 8, -6> color White }
light_source { <4, 6, -2> color rgb <0.5, 0.45, 0.4> spotlight point_at <1.5, 0, 0> radius 18 falloff 30 }
plane { y, 0 pigment { color rgb <0.75, 0.75, 0.7> } finish { diffuse 0.7 ambient 0.05 } }
#declare Ball = sphere { <0, 1, 0>, 1 }
object { Ball pigment { Red } finish { phong 0.8 phong_size 60 } translate -1.6*x }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> pigment { color Green } finish { specular 0.5 roughness 0.02 } rotate y*30 translate <1.6, 0, 0.3> }
#macro Post(P, R)
  cylinder { P, P + y*1.5, R pigment { color rgb <0.2, 0.3, 0.9> } }
#end
#for (I, 0, 2)
  Post(<-2 + I*2, 0, 3>, 0.2)
#end
difference {
  box { -0.5, 0.5 }
  sphere { 0, 0.65 }
  pigment { Yellow }
  rotate <10, 20, 0>
  translate <0, 0.5, -2>
}
torus { 0.6, 0.15 pigment { Orange } translate <2.6, 0.15, -1.5> }
cone { <-2.6, 0, -1.5>, 0.5, <-2.6, 1, -1.5>, 0 pigment { Cyan } }
disc { <0, 0.01, 1.2>, y, 0.5 pigment { Magenta } }
sphere { <0.2, 2.4, 2>, 0.6 pigment { color rgb 0.05 } finish { reflection 0.8 ambient 0 diffuse 0.1 } }
