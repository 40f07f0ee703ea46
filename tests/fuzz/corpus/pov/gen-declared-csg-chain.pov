#declare A = sphere { 0, 1 }
#for (I, 1, 100000)
#declare A = union { object { A } sphere { 0, 1 } }
#end
object { A }
