#while (1) #include "colors.inc" #end
