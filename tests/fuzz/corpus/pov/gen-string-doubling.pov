#declare S = "ab";
#for (I, 1, 64) #declare S = concat(S, S); #end
