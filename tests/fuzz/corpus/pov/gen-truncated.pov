#version 3.7;
#include "colors.inc"
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color White }
#declare R = 0.5;
#macro Ball