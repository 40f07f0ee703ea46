#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp; the Glint scene beside it is its hand
// translation (z negated: POV-Ray is left-handed). Render with tools/pov-shading-reference.
global_settings { assumed_gamma 1.0 ambient_light <0.5, 0.7, 1> }
camera { location <0, 1, -5> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.05, 0.05, 0.1> }
light_source { <-5, 5, -5> color rgb <1, 0.9, 0.8> }
plane { y, -1 pigment { rgb <0.8, 0.6, 0.4> } }
sphere { <-1.1, 0, 0>, 0.9 pigment { rgb <0.9, 0.5, 0.2> } finish { ambient 0 diffuse 0.2 emission <0.7, 0.5, 0.3> } }
sphere { <1.1, 0, 0>, 0.9 pigment { rgbt <0.2, 0.5, 0.9, 0.5> } finish { ambient <0.3, 0.2, 0.1> emission 0.6 } }
