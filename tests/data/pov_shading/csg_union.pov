#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// A union as a CSG operand: two spheres cut out of a box, and a union intersected with a slab
// (Glint makes such unions merges; their spheres do not overlap, so no inner surface differs).
global_settings { assumed_gamma 1.0 }
camera { location <1, 3, -5> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.1, 0.1, 0.1> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, -1 pigment { rgb 0.8 } }
difference {
  box { <-1.5, -1, -1>, <0.5, 0.5, 1> }
  union { sphere { <-1, 0.5, -0.5>, 0.6 } sphere { <0.2, 0.5, 0.4>, 0.5 } }
  pigment { rgb <0.9, 0.5, 0.2> }
}
intersection {
  union { sphere { <1.6, 0, 0>, 0.7 } sphere { <1.6, 0, 1.6>, 0.7 } }
  box { <0.8, -0.3, -1>, <2.5, 0.3, 2.5> }
  pigment { rgb <0.3, 0.5, 0.9> }
}
