asin(2)
acos(-3/2)
sqrt(-1)
tan(pi/2)
0^-1
