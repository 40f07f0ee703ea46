#version 3.7;
#include "colors.inc"
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color White }
#declare R = 0.5;
#macro Ball(P) sphere { P, R pigment { color Red } } #end
#for (I, 0, 2) Ball(<I, 0, 0>) #end
union { box { -1, 1 } cylinder { 0, y, 0.5 } translate -2 * x }
