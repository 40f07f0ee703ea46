#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// Spotlight angles POV-Ray takes by their cosines alone: radius -90 with falloff 90 and
// tightness 1 (a cosine lobe over the hemisphere, as radiosity/cornell.pov has it), a falloff
// past 90 degrees, and a falloff inside the radius (a hard-edged cone).
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -6> look_at <0, 0, 0> right x*4/3 up y }
background { rgb <0.1, 0.1, 0.1> }
light_source { <-3, 2, 0> color rgb <0.8, 0.4, 0.2> spotlight radius -90 falloff 90 tightness 1 point_at <-3, 0, 0> }
light_source { <0, 3, 2> color rgb <0.2, 0.8, 0.3> spotlight radius 20 falloff 100 point_at <0, 0, 2> }
light_source { <3, 3, -1> color rgb <0.3, 0.4, 0.9> spotlight radius 40 falloff 15 point_at <3, 0, -1> }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0 diffuse 1 } }
