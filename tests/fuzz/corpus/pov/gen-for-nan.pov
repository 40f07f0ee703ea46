#for (I, 0, 0/0) #end
#for (I, 0, 1, 1e-300) #end
