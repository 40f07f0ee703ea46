// A blob against POV-Ray 3.7 (tools/pov-reference): sphere components (a negative one, one
// moved by its own translate), the threshold, and a second blob with a cylinder component.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> right x*4/3 angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb <0.7, 0.7, 0.65> } }
blob {
  threshold 0.6
  sphere { <0.5, 0, 0>, 1, 1 }
  sphere { <-0.25, 0.43, 0>, 1, strength 1 }
  sphere { <0, 0, 0>, 1, 1 translate <-0.25, -0.43, 0> }
  sphere { <0, 0, -0.4>, 0.5, -0.8 }
  pigment { color rgb <0.9, 0.6, 0.1> }
  finish { phong 0.5 }
  translate <-1.2, 1, 0>
}
blob {
  threshold 0.5
  cylinder { <-0.6, 0, 0>, <0.6, 0, 0>, 0.5, 1 }
  sphere { <0.6, 0.3, 0>, 0.6, 1 }
  sturm
  pigment { color rgb <0.3, 0.4, 0.9> }
  rotate y*-30 translate <1.4, 0.6, 0>
}
