#declare S = str(1, 1e300, 1e300);
#declare T = str(1, -1e300, 0/0);
#declare C = chr(1e300);
#declare V = vstr(1e300, x, ",", 1e300, 1e300);
