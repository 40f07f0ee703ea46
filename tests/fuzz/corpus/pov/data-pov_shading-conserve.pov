#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp; the Glint scene beside it is its hand
// translation (z negated: POV-Ray is left-handed). Render with tools/pov-shading-reference.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.2, 0.3, 0.5> }
light_source { <-5, 5, -5> color rgb 1 }
plane { y, -1 pigment { rgb <0.8, 0.6, 0.4> } }
sphere { <-1.1, 0, 0>, 0.9 pigment { rgbft <0.3, 0.8, 0.3, 0.4, 0.3> } finish { reflection 0.4 conserve_energy } }
sphere { <1.1, 0, 0>, 0.9 pigment { rgbft <0.3, 0.8, 0.3, 0.4, 0.3> } finish { reflection { 0, 1 fresnel } conserve_energy } interior { ior 1.4 } }
