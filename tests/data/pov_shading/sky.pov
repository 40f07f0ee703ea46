#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// A sky_sphere: a gradient with a colour map, turned by the sky's own rotations, seen directly
// above the horizon and in a mirror sphere, over a plane that hides the lower half.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1, 0> right x*4/3 up y angle 70 }
// Declared with half the rotation, the other half given where it is used.
#declare Sky = sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.9, 1>] [0.5 rgb <0.3, 0.5, 0.9>] [1 rgb <0.1, 0.1, 0.4>] }
            scale 2 translate -1 }
  rotate 10*z
}
sky_sphere { Sky rotate 10*z }
light_source { <3, 6, -4> color rgb 1 }
plane { y, -1 pigment { rgb <0.5, 0.45, 0.4> } }
sphere { <0, 0.5, 0>, 1 pigment { rgb 0.1 } finish { ambient 0 diffuse 0.1 reflection 0.8 } }
