// povcompare's second test scene (the HTML report's): a mirror sphere beside a blue one on a
// plane, two point lights. mirror.json is its hand translation.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> right x*4/3 }
light_source { <-5, 7, -4> color rgb <0.8, 0.8, 0.8> }
light_source { <4, 5, -5> color rgb <0.4, 0.4, 0.5> }
sphere { <-1.1, 1, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.7 specular 0.5 } }
sphere { <1.2, 0.7, -0.5>, 0.7 pigment { rgb <0.1, 0.3, 0.8> } finish { phong 0.4 } }
plane { y, 0 pigment { rgb <0.7, 0.6, 0.5> } finish { reflection 0.1 } }
