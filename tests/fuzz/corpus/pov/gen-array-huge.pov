#declare A = array[100000000];
