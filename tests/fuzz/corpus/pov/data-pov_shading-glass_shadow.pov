#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp; the Glint scene beside it is its hand
// translation (z negated: POV-Ray is left-handed). Render with tools/pov-shading-reference.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.1, 0.1, 0.1> }
light_source { <1, 6, -2> color rgb 1 }
plane { y, -1 pigment { rgb 0.9 } finish { ambient 0.05 diffuse 0.8 } }
sphere { <-1.1, 0, 0>, 0.8 pigment { rgbf <1, 0.3, 0.2, 0.85> } finish { ambient 0 diffuse 0.05 specular 0.5 roughness 0.01 } interior { ior 1.5 } }
sphere { <1.1, 0, 0>, 0.8 pigment { rgb <0.2, 0.4, 0.9> } }
