#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp; the Glint scene beside it is its hand
// translation (z negated: POV-Ray is left-handed). Render with tools/pov-shading-reference.
global_settings { assumed_gamma 1.0 max_trace_level 30 adc_bailout 0.05 }
camera { location <0.3, 0.2, -5> look_at <0.8, 0.3, 0> right x*4/3 up y }
background { rgb <0.7, 0.8, 1> }
light_source { <2, 3, -3> color rgb 1 }
plane { z, 3 pigment { rgb <0.9, 0.9, 0.7> } finish { ambient 0 diffuse 0.2 reflection 0.6 } }
plane { z, -8 pigment { rgb <0.7, 0.9, 0.9> } finish { ambient 0 diffuse 0.2 reflection 0.7 } }
sphere { <0, 0, 0>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } }
