#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp; the Glint scene beside it is its hand
// translation (z negated: POV-Ray is left-handed). Render with tools/pov-shading-reference.
// Soft shadows of an area_light: a 5 x 5 grid subdivided once whatever its corners say
// (adaptive 1) and further where they differ, and a spotlight's 4 x 4 disc turned to each point.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.1, 0.1, 0.1> }
light_source { <1, 5, -1.1> color rgb 0.8 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 1 }
light_source { <-3, 4, -2> color rgb <0.4, 0.3, 0.2> spotlight point_at <0, -1, 0> radius 30 falloff 40
               area_light <1.5, 0, 0>, <0, 1.5, 0>, 4, 4 adaptive 0 circular orient }
plane { y, -1 pigment { rgb 0.9 } finish { ambient 0.05 diffuse 0.8 } }
sphere { <-1.1, 0, 0>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
box { <0.4, -1, -0.5>, <1.6, 0.2, 0.7> pigment { rgb <0.2, 0.4, 0.9> } }
// Small enough that only the grid's middle points see it: adaptive 1 is what finds its shadow.
sphere { <1.1, 1.5, -1.3>, 0.15 pigment { rgb 0.8 } }
