// povcompare's --clean test: a scene Glint cannot read (a misspelt keyword), left out too.
#version 3.7;
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> }
sphre { <0, 1, 0>, 1 pigment { rgb 1 } }
