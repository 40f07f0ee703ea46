#declare A = sphere { 0, 1 }
#for (I, 1, 64)
#declare A = union { object { A } object { A } }
#end
object { A }
