#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp; the Glint scene beside it is its hand
// translation (z negated: POV-Ray is left-handed). Render with tools/pov-shading-reference.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.9, 0.9, 0.9> }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, -1 pigment { rgb <0.8, 0.3, 0.3> } }
sphere { <-1.1, 0, 0>, 0.9 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.3 fade_distance 0.5 fade_power 2 fade_color <0.2, 0.5, 0.9> } }
sphere { <1.1, 0, 0>, 0.9 pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1 fade_distance 1 fade_power 1001 fade_color <0.9, 0.6, 0.1> } }
