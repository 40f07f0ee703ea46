#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// image_map (image_map.png, 16 x 12, its alpha from 1 at the top to 0.4 at the bottom): on a
// wall, planar and repeating without interpolation; on a box, planar once, bilinear, where the
// alpha and the clear outside let the wall through; on a sphere, spherical with normalized
// distance; on a cylinder, cylindrical once with bicubic; on a small sphere, uv_mapping.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.4, -4> look_at <0, 0.2, 0> right x*4/3 up y angle 60 }
light_source { <-3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { z, 2
  pigment { image_map { png "image_map.png" } scale <2.4, 1.8, 1> rotate 10*z }
  finish { ambient 0.3 }
}
box { <-2.2, -1.2, 0.4>, <-0.2, 1.4, 0.5>
  pigment { image_map { png "image_map.png" once interpolate 2 } scale <1.6, 1.2, 1> translate <-1.9, -0.5, 0> }
}
sphere { 0, 0.75
  pigment { image_map { png "image_map.png" map_type 1 interpolate 4 } rotate <20, -30, 0> }
  finish { phong 0.5 }
  translate <0.9, 0.55, 0>
}
cylinder { <0, -0.1, 0>, <0, 0.9, 0>, 0.4
  pigment { image_map { "image_map.png" map_type 2 once interpolate 3 } scale <1, 0.8, 1> rotate -40*y }
  translate <0.35, -1, -0.6>
}
sphere { 0, 0.35
  texture { uv_mapping pigment { image_map { png "image_map.png" interpolate 2 } } }
  rotate 30*y
  translate <1.5, -0.8, -0.8>
}
