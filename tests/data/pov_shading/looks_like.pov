#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// looks_like: a glowing sphere drawn where each light is, moved with it by the light's own
// translation after looks_like, and casting no shadow from either light (else the floor would
// be dark under the lamps).
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.5, 0> right x*4/3 up y }
background { rgb <0.1, 0.1, 0.1> }
light_source { <0, 0, 0> color rgb <1, 0.9, 0.8>
  looks_like { sphere { 0, 0.25 pigment { rgb <1, 0.9, 0.6> } finish { ambient 1 diffuse 0 } } }
  translate <-1, 2, 0> }
#declare Lamp = light_source { <0, 0, 0> color rgb 0.5
  looks_like { box { -0.2, 0.2 pigment { rgb <0.6, 0.8, 1> } finish { emission 1 ambient 0 diffuse 0 } rotate 30*y } } }
light_source { Lamp translate <1.2, 1.2, -0.5> }
plane { y, -1 pigment { rgb 0.8 } finish { ambient 0.05 diffuse 0.8 } }
sphere { <0, 0, 0.5>, 0.6 pigment { rgb <0.3, 0.7, 0.3> } finish { phong 0.6 } }
