#declare F = function { x }
#for (I, 1, 100000)
#declare F = function { F(x, y, z) + 1 }
#end
isosurface { function { F(x, y, z) } contained_by { box { -1, 1 } } }
