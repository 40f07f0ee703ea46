// povcompare's --clean test: sphere.pov's scene in a fog, which Glint reads with a warning
// (fog is not imported), so that --clean leaves it out.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-4, 6, -3> color rgb <1, 1, 1> }
sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } }
fog { distance 10 color rgb 0.5 }
