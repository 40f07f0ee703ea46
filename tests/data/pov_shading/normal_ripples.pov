#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// The ripples normal: frequency and phase, bump_size.
// A reflective sphere (its normal in texture { }, then the object
// moved) over a plane whose normal is #declared and placed where it is used.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.3, 0> right x*4/3 up y angle 60 }
light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 2, -2> color rgb <0.4, 0.4, 0.5> }
#declare Floor = normal { ripples bump_size 0.9 scale 0.5 }
plane { y, -1 pigment { rgb <0.5, 0.45, 0.4> } normal { Floor } finish { phong 0.5 } }
sphere { 0, 1
  texture { pigment { rgb <0.8, 0.5, 0.3> } normal { ripples 0.6 frequency 3 phase 0.2 } finish { phong 0.8 phong_size 60 reflection 0.2 } }
  scale 1.1 translate <0.2, 0.1, 0.3>
}
