#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// Slope patterns with slope_map: a gradient turned into ridges by a map of heights and slopes
// (an entry repeated for a crease), and a turbulent marble on the plane with another map.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.3, 0> right x*4/3 up y angle 60 }
light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 2, -2> color rgb <0.4, 0.4, 0.5> }
plane { y, -1 pigment { rgb <0.5, 0.45, 0.4> } finish { phong 0.5 }
  normal { marble 0.7 turbulence 0.5 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.5 }
}
sphere { 0, 1
  texture { pigment { rgb <0.8, 0.5, 0.3> } finish { phong 0.8 phong_size 60 }
    normal { gradient x, 1 slope_map { [0 <0, 2>] [0.5 <1, 2>] [0.5 <1, -2>] [1 <0, -2>] }
             accuracy 0.01 scale 0.3 rotate 30*z } }
  translate <0.2, 0.1, 0.3>
}
