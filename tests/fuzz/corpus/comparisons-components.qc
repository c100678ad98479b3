# comparisons, components, angles in degrees, continuation: each must fail or work cleanly
a == b == c
1 == 1 == 1
(1 == 1) == (1 != 1)
v.
..x
.x
[1, 2, 3].
[1, 2, 3].x.y
(1 == 1).x
screw(trans([0, 0, 1])).angle.x
:angles deg
angle(i).y
euler(i, "ZYX").x == 0
rotvec(i) ~= rotvec(j)
screw(i) == screw(i)
[1, 2, 3]°°
i × i × i
(0, 0) == 0
2 +
1 +
