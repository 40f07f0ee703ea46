#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp; the Glint scene beside it is its hand
// translation (z negated: POV-Ray is left-handed). Render with tools/pov-shading-reference.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.6, 0.7, 0.9> }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, -1 pigment { rgb <0.3, 0.5, 0.3> } }
sphere { <-1.1, 0, 0>, 0.9 pigment { rgb <0.9, 0.6, 0.2> }
  finish { ambient 0.05 diffuse 0.3 specular 0.6 roughness 0.02 metallic
           reflection { 0.1, 1 fresnel metallic 0.8 } }
  interior { ior 1.5 } }
sphere { <1.1, 0, 0>, 0.9 pigment { rgb <0.2, 0.3, 0.8> }
  finish { diffuse 0.4 phong 0.8 phong_size 20 metallic 0.5
           reflection { 0.05, 0.8 falloff 2 exponent 0.7 } } }
