#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// texture_map and texture lists: a sphere's gradient blends fully lit textures (a shiny
// reflective one, a dented matte one, a declared layered one and a transmitting mirror entry
// written in place), each with its own normal and finish, the map moved and scaled with its
// entries; a floor's checker of a declared texture and a wood texture_map; the shadows are
// the blend of what the entries let through.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.4, -4> look_at <0, 0.1, 0> right x*4/3 up y angle 60 }
light_source { <-3, 5, -4> color rgb 1 }
#declare Shiny = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.9 reflection 0.25 } }
#declare Matte = texture { pigment { rgb <0.2, 0.4, 0.9> } normal { dents 0.6 scale 0.3 }
                           finish { diffuse 0.9 } }
#declare Glazed =
  texture { pigment { checker rgb 1 rgb <0.1, 0.1, 0.1> scale 0.25 } }
  texture { pigment { rgbf <0.3, 1, 0.3, 0.7> } finish { specular 0.6 roughness 0.02 } }
sphere { 0, 1
  texture { gradient y
    texture_map { [0.1 Shiny] [0.45 Matte] [0.55 Glazed]
                  [0.9 pigment { rgbt <1, 1, 1, 0.6> } finish { reflection 0.4 }] }
    scale 0.7 translate <0, 0.2, 0> }
  translate <-0.4, 0, 0.4>
}
// A floor that ends short of the horizon, where the hit point's rounding (single precision in
// Glint, double in POV-Ray) would move the dents and the wood by more than the half-float
// rounding of the reference.
box { <-3.5, -2, -2.5>, <3.5, -1, 4>
  texture { checker texture { Matte }
    texture { wood texture_map { [0 Shiny] [1 pigment { rgb <0.9, 0.8, 0.6> }] } scale 0.3 }
    scale 0.7 }
}
sphere { <1.3, -0.5, -0.3>, 0.5
  texture { checker texture { pigment { rgbf <1, 0.5, 0.2, 0.8> } }
                    texture { pigment { rgb <0.3, 0.3, 0.3> } finish { phong 0.7 } }
            scale 0.3 }
}
