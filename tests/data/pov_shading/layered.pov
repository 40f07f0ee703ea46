#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// Layered textures, each layer with its own pigment, normal and finish: a clear phong and
// reflective coat over a diffuse checker floor; a declared stack of a bumpy red filter coat
// over a reflective gradient; a spotted, partly transmitting layer written over a declared
// object's own texture (POV-Ray layers it on top); and two see-through layers whose product of
// filter and transmit colours the shadow behind them.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.4, -4> look_at <0, 0.1, 0> right x*4/3 up y angle 60 }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, -1
  texture { pigment { checker rgb <0.8, 0.7, 0.3> rgb <0.2, 0.3, 0.6> scale 0.5
                      translate 0.25*y }
            finish { diffuse 0.8 } }
  texture { pigment { rgbt <1, 1, 1, 0.7> } finish { phong 0.8 phong_size 20 reflection 0.2 } }
}
#declare Coat =
  texture { pigment { gradient y color_map { [0 rgb <1, 1, 1>] [1 rgb <0.1, 0.2, 0.9>] } }
            finish { diffuse 0.7 reflection 0.3 } }
  texture { pigment { rgbf <1, 0.3, 0.2, 0.6> } normal { bumps 0.4 scale 0.2 }
            finish { phong 1 phong_size 60 } }
sphere { <-0.9, 0, 0.6>, 0.9 texture { Coat } }
#declare Ball = sphere { <1.2, -0.35, 0.2>, 0.65
  texture { pigment { rgb <0.2, 0.7, 0.3> } finish { specular 0.5 } } }
object { Ball
  texture { pigment { bozo color_map { [0.5 rgbt <1, 1, 1, 1>] [0.5 rgbt <0.9, 0.9, 0.8, 0.3>] }
                      scale 0.25 } } }
sphere { <0.4, -0.55, -1.2>, 0.45
  texture { pigment { rgbf <0.4, 0.9, 1, 0.9> } }
  texture { pigment { rgbt <1, 0.6, 0.4, 0.5> } finish { phong 0.5 } }
}
