# The lecture's Example 2 as a picture: the translation q̌ = trans(T), T = (0, 2, 4), moves the
# point x = (3, 1, 0) to F(x) = (3, 3, 4). draw(q̌, x, FILE) writes the world frame, the moved
# frame q̌ at T, the arrow of the translation T and x going to F(x). Seen from azimuth -30°: from
# the default 30° the path x → F(x), parallel to T, would lie on T's arrow. ("screw" would add the
# screw axis: a pure translation is a screw of angle 0 along T/‖T‖, displacement ‖T‖ = 2√5.)

qT = trans([0, 2, 4])
F(qT, [3, 1, 0])                                        # expect: (1, 0, 0, (3, 3, 4))
screw(qT).displacement                                  # expect: 2√5
draw(qT, [3, 1, 0], "azimuth=-30", "example-2-translation.svg")   # expect: "example-2-translation.svg"
