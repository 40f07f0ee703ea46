// A bicubic patch against POV-Ray 3.7 (tools/pov-reference): a saddle-like sheet of 16 points,
// type 1, with POV-Ray's flatness and steps, seen from above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -5> look_at <0, 0.4, 0> right x*4/3 angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <5, 4, -3> color rgb 0.4 }
plane { y, -0.5 pigment { color rgb <0.7, 0.7, 0.65> } }
bicubic_patch {
  type 1 flatness 0.01 u_steps 4 v_steps 4
  <-1.5, 0, -1.5>, <-0.5, 1, -1.5>, <0.5, -0.5, -1.5>, <1.5, 0.5, -1.5>,
  <-1.5, 0.5, -0.5>, <-0.5, 1.5, -0.5>, <0.5, 0.5, -0.5>, <1.5, 0, -0.5>,
  <-1.5, 0, 0.5>, <-0.5, -0.5, 0.5>, <0.5, 1.5, 0.5>, <1.5, 1, 0.5>,
  <-1.5, 0.5, 1.5>, <-0.5, 0, 1.5>, <0.5, 0.5, 1.5>, <1.5, 0, 1.5>
  pigment { color rgb <0.9, 0.5, 0.2> }
  finish { phong 0.4 }
  rotate y*20
}
