# Gimbal lock: with the middle angle of "ZYX" at 90°, the first and the third axes line up. Turning
# the first angle by 60° and turning the third by -60° then move the frame the same way: the two
# strips below, drawn from the two paths, are the same bytes (draw writes what the rotations are,
# not how they were typed), and euler can give back only the difference of the two angles.

start = fromeuler("ZYX", 0, 90°, 0)
yaw = fromeuler("ZYX", 60°, 90°, 0)
roll = fromeuler("ZYX", 0, 90°, -60°)
yaw == roll                                                 # expect: true
euler(roll, "ZYX")                                          # expect: (π/3, π/2, 0) # expect warning: gimbal lock: the first and third axes line up, so only the sum or the difference of their angles is determined; the third angle is set to 0
drawpath(start, yaw, 3, "gimbal-lock-yaw.svg")              # expect: "gimbal-lock-yaw.svg"
drawpath(start, roll, 3, "gimbal-lock-roll.svg")            # expect: "gimbal-lock-roll.svg"
