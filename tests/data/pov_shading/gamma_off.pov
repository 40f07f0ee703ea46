#version 3.6;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// gamma_off: gamma.pov without its assumed_gamma. POV-Ray 3.7 turns gamma correction off for a
// scene before 3.7 that gives none (a parse warning): lit with its colours as written, and its
// linear image the render to the power of the default display gamma, 2.2, as gamma.pov's.
camera { location <0, 1.5, -5> look_at <0, 0.5, 0> right x*4/3 up y }
background { rgb <0.2, 0.3, 0.5> }
light_source { <-3, 5, -4> color rgb <1, 0.95, 0.9> }
light_source { <4, 3, -2> color rgb 0.4 }
plane { y, -1 pigment { checker rgb 0.8 rgb <0.3, 0.2, 0.1> } finish { ambient 0.2 diffuse 0.6 } }
sphere { <-0.9, 0.3, 0>, 0.8 pigment { rgb <0.7, 0.3, 0.2> } finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 40 } }
sphere { <1.0, 0.2, 0.4>, 0.7
  pigment { gradient y color_map { [0 rgb <0.1, 0.2, 0.8>] [1 rgb <0.9, 0.9, 0.2>] } scale 1.4 translate -0.5*y }
  finish { ambient 0.15 diffuse 0.6 specular 0.4 roughness 0.02 } }
