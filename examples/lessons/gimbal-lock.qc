# Gimbal lock: Euler angles lose a degree of freedom, quaternions do not
# yaw ψ, pitch θ, roll φ about the moving z, y, x axes (the sequence ZYX)
# step:   1. fromeuler(seq, a, b, c) = (3cos(π/24)/4 + cos(π/8)/4 - cos(7π/24)/4, (3cos(π/24)/4 - cos(π/8)/4 - cos(7π/24)/4, cos(π/8)/4 + 3cos(7π/24)/4 - cos(π/24)/4, cos(π/24)/4 + cos(π/8)/4 - 3cos(7π/24)/4))
# step:   2. q = (3cos(π/24)/4 + cos(π/8)/4 - cos(7π/24)/4, (3cos(π/24)/4 - cos(π/8)/4 - cos(7π/24)/4, cos(π/8)/4 + 3cos(7π/24)/4 - cos(π/24)/4, cos(π/24)/4 + cos(π/8)/4 - 3cos(7π/24)/4))
# step:   1. R = matrix(q) = [[√6/4, (3√2-2)/8, √(18+12√2)/8],
# step:                       [1/(2√2), √(18+12√2)/8, (√2-6)/8],
# step:                       [-1/√2, √6/4, 1/(2√2)]]
# step:   2. (a, b, c) = atan2 / asin of the entries of R = (π/6, π/4, π/3)
q = fromeuler("ZYX", π/6, π/4, π/3)
euler(q, "ZYX")              # expect: (π/6, π/4, π/3)
# at a pitch of π/2 the yaw and roll axes line up: only ψ − φ is determined
# step:   1. fromeuler(seq, a, b, c) = (cos(π/24)/√2, (-sin(π/24)/√2, cos(π/24)/√2, sin(π/24)/√2))
# step:   2. locked = (cos(π/24)/√2, (-sin(π/24)/√2, cos(π/24)/√2, sin(π/24)/√2))
# step:   1. R = matrix(q) = [[0, -√(2-√3)/2, √(2+√3)/2],
# step:                       [0, √(2+√3)/2, √(2-√3)/2],
# step:                       [-1, 0, 0]]
# step:   2. (a, b, c) = atan2 / asin of the entries of R = (π/12, π/2, 0)
locked = fromeuler("ZYX", π/4, π/2, π/6)
euler(locked, "ZYX")         # expect: (π/12, π/2, 0)    # expect warning: gimbal lock: the first and third axes line up, so only the sum or the difference of their angles is determined; the third angle is set to 0
# two different triples give the one rotation, so the angles cannot be recovered
# step:   1. fromeuler(seq, a, b, c) = (cos(π/24)/√2, (-sin(π/24)/√2, cos(π/24)/√2, sin(π/24)/√2))
fromeuler("ZYX", π/12, π/2, 0) ~= locked # expect: true
# the quaternion is the rotation itself, whatever the pitch: its axis and angle are unique
# step:   1. angle(q) = ≈1.58783423796212
angle(locked)                # expect: ≈1.58783423796212
# step:   1. axis(q) = (≈-0.129428307995564, ≈0.98310560276036, ≈0.129428307995564)
axis(locked)                 # expect: (≈-0.129428307995564, ≈0.98310560276036, ≈0.129428307995564)
# step:   1. (0, [1, 0, 0]) = (0, (1, 0, 0))
# step:   2. locked⁻¹ = locked̄ / ‖locked‖² = (cos(π/24)/√2, (sin(π/24)/√2, -cos(π/24)/√2, -sin(π/24)/√2))
# step:   3. locked [1, 0, 0] = (sin(π/24)/√2, (cos(π/24)/√2, sin(π/24)/√2, -cos(π/24)/√2))
# step:   4. locked [1, 0, 0] locked⁻¹ = (0, (0, 0, -1))
# step:   5. R_locked([1, 0, 0]) = locked [1, 0, 0] locked⁻¹ = (0, 0, -1)
R(locked, [1, 0, 0])         # expect: (0, 0, -1)
