#version 3.7;
// Reference for tests/unit/pov_shading_test.cpp (imported by Glint's SDL importer, no hand
// translation). Render with tools/pov-shading-reference.
// pigment_map whose entries are plain colours, a #declared pigment among them: blended as a
// color_map is, on a sphere with a gradient and on a plane with a turbulent marble.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.3, 0> right x*4/3 up y angle 60 }
light_source { <-3, 5, -4> color rgb 1 }
#declare Teal = pigment { rgb <0.1, 0.6, 0.6> }
plane { y, -1
  pigment { marble turbulence 0.6 scale 0.7
    pigment_map { [0 color rgb <0.9, 0.8, 0.6>] [0.5, rgb <0.4, 0.2, 0.1>] [1 Teal] } }
}
sphere { 0, 1
  pigment { gradient y pigment_map { [0.2 rgb <1, 0.3, 0.2>] [0.6 Teal] [0.8 rgb 1] } scale 0.8 }
  finish { phong 0.6 }
  translate <0.2, 0.1, 0.3>
}
