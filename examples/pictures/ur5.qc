# The UR5 arm of examples/robot-arm.qc at its pose θ = (0, -π/2, 0, -π/2, 0, 0), drawn as a chain:
# draw(link1, …, link6, FILE) writes the segments between the joints' origins and each link's frame
# (x red, y green, z blue), numbered from the base.

link1 = dh(0,     0.089159, 0,        π/2)
link2 = dh(-π/2,  0,        -0.425,   0)
link3 = dh(0,     0,        -0.39225, 0)
link4 = dh(-π/2,  0.10915,  0,        π/2)
link5 = dh(0,     0.09465,  0,        -π/2)
link6 = dh(0,     0.0823,   0,        0)
F(link1 * link2 * link3 * link4 * link5 * link6, [0, 0, 0])   # expect: (1, 0, 0, (0, -3829/20000, 1001059/1000000))
draw(link1, link2, link3, link4, link5, link6, "ur5.svg")     # expect: "ur5.svg"
