// povcompare's test scene: a sphere on a plane under one point light, classic finish.
// sphere.json is its hand translation into Glint's JSON. Every linear value it renders is below
// 0.86 (ambient 0.08 + diffuse 0.48 + phong 0.3 at most), so that a reference 0.01 brighter
// everywhere is not clipped (tools.povcompare.ref).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-4, 6, -3> color rgb <1, 1, 1> }
sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.3 } }
plane { y, 0 pigment { rgb <0.6, 0.6, 0.6> } }
