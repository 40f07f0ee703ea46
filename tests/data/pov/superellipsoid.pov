#version 3.7;
// Reference for tests/unit/pov_shapes_test.cpp: superellipsoids, rounded-box and pillow-like,
// under rotations and a non-uniform scale. Render with tools/pov-reference.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.2, 0> right x*4/3 up y }
light_source { <4, 6, -5> color rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
plane { y, -1 pigment { rgb 0.6 } }
superellipsoid { <0.25, 0.25> pigment { rgb <0.9, 0.4, 0.3> } finish { phong 0.5 } rotate <20, 30, 0> translate <-1.6, 0, 0> }
superellipsoid { <1, 0.2> pigment { rgb <0.3, 0.6, 0.9> } scale <0.8, 0.5, 0.8> rotate 45*y translate <0.6, -0.3, 0> }
superellipsoid { <2.5, 0.6> pigment { rgb <0.4, 0.8, 0.4> } scale 0.6 translate <2, 0.2, 0.5> }
