# Gimbal lock: with the middle angle of "ZYX" at 90°, the first and the third axes line up, and
# (30°, 90°, 0) and (0, 90°, -30°) are one and the same rotation. Both pictures are the same
# bytes: draw writes what the rotation is, not how it was typed.

q1 = fromeuler("ZYX", 30°, 90°, 0)
q2 = fromeuler("ZYX", 0, 90°, -30°)
q1 == q2                                                # expect: true
euler(q1, "ZYX")                                        # expect: (π/6, π/2, 0) # expect warning: gimbal lock: the first and third axes line up, so only the sum or the difference of their angles is determined; the third angle is set to 0
draw(q1, "gimbal-lock.svg")                             # expect: "gimbal-lock.svg"
draw(q2, "gimbal-lock-again.svg")                       # expect: "gimbal-lock-again.svg"
