# A three-link planar arm, composed from dual quaternions: each joint is a rotation about z,
# each link a translation along the joint's x axis. The chain is one product; applying it to the
# origin gives the end-effector. Checked by hand: headings 90°, 0°, 45° with links 2, 1, √2 put
# the joints at (0, 2, 0), (1, 2, 0) and the tip at (2, 3, 0).

z = [0, 0, 1]
joint1 = (rot(z, π/2), 0)           # (q, 0): a rotation as a dual quaternion
link1  = trans([2, 0, 0])
joint2 = (rot(z, -π/2), 0)
link2  = trans([1, 0, 0])
joint3 = (rot(z, π/4), 0)
link3  = trans([√2, 0, 0])

F(joint1 * link1, [0, 0, 0])                  # expect: (1, 0, 0, (0, 2, 0))
F(joint1 * link1 * joint2 * link2, [0, 0, 0]) # expect: (1, 0, 0, (1, 2, 0))

arm = joint1 * link1 * joint2 * link2 * joint3 * link3
F(arm, [0, 0, 0])                             # expect: (1, 0, 0, (2, 3, 0))

# composition is multiplication: applying the links one after another gives the same point
F(joint1, F(link1, F(joint2, F(link2, F(joint3, F(link3, point([0, 0, 0])))))))   # expect: (1, 0, 0, (2, 3, 0))

# a point held in the gripper, 1 unit ahead of the tip, in base coordinates
F(arm, [1, 0, 0])                             # expect: (1, 0, 0, ((4+√2)/2, (6+√2)/2, 0))
