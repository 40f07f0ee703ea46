sphere { <1e308, 1e308, 1e308> * 10, 1e308 }
box { -1e300, 1e300 scale 0 }
mesh2 { vertex_vectors { 1e300, <0, 0, 0> } face_indices { 1, <0, 1e300, -1e300> } }
polygon { 1e300, <0, 0>, <1, 0>, <0, 1> }
light_source { 0 color 1 area_light x, y, 1e300, -1e300 adaptive 1e300 }
polynomial { 4, xyz(1e300, 0, 0): 1 }
