#declare A = array[10000];
#for (I, 1, 1000000) #declare B = A; #end
