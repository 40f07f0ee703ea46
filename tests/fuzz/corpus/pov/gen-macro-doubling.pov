#macro D(N) #if (N > 0) D(N - 1) D(N - 1) #end #end
D(60)
