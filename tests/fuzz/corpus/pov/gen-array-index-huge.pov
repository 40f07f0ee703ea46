#declare A = array[3];
#declare B = A[1e300];
#declare C = A[-1e300];
