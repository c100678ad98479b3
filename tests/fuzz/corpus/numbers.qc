1.2.3
1e
.e5
2eps
