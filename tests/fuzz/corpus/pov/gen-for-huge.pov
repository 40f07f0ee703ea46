#for (I, 0, 1e300) #end
