#macro F(N) (F(N - 1) + 1) #end
#declare X = F(10);
