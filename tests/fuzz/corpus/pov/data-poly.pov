// Polynomial surfaces against POV-Ray 3.7 (tools/pov-reference): a torus as a quartic bounded by
// a sphere, a cubic clipped by a box, and POV-Ray 3.7's polynomial { } form of an ellipsoid.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> right x*4/3 angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb <0.7, 0.7, 0.65> } }
#declare r0 = 0.7; #declare r1 = 0.25;
#declare a = r0*r0 + r1*r1; #declare b = r0*r0 - r1*r1;
quartic {
  < 1,   0,   0,   0,   2,   0,   0,   2,   0, -2*a,
    0,   0,   0,   0,   0,   0,   0,   0,   0,    0,
    1,   0,   0,   2,   0, 2*b,   0,   0,   0,    0,
    1,   0, -2*a,  0, b*b >
  sturm
  bounded_by { sphere { 0, r0 + r1 } }
  pigment { color rgb <0.9, 0.3, 0.2> }
  finish { phong 0.5 }
  rotate x*-40 translate <-1.8, 0.8, 0>
}
// z = x^3 - x as a cubic surface: x^3 - x - z = 0.
cubic {
  < 1, 0, 0, 0, 0, 0, 0, 0, 0, -1,
    0, 0, 0, 0, 0, 0, 0, 0, -1, 0 >
  clipped_by { box { <-1.2, -0.5, -1>, <1.2, 0.5, 1> } }
  pigment { color rgb <0.3, 0.8, 0.3> }
  translate <0.2, 0.5, 0.5>
}
polynomial { 2,
  xyz(2, 0, 0): 1, xyz(0, 2, 0): 4, xyz(0, 0, 2): 1, xyz(0, 0, 0): -0.36
  pigment { color rgb <0.2, 0.4, 0.9> }
  translate <1.9, 0.3, -0.8>
}
