# slerp from the identity to a quarter turn about z: drawpath(q0, q1, n, FILE) writes the frames at
# t = 0, 1/n, …, 1 side by side; with "animate", one frame moving through n + 1 key frames, as an
# SVG animation for the projector (SMIL, no script).

q1 = rot([0, 0, 1], π/2)
slerp(1, q1, 1/2)                                       # expect: (√(2+√2)/2, (0, 0, √(2-√2)/2))
drawpath(1, q1, 4, "slerp-strip.svg")                   # expect: "slerp-strip.svg"
drawpath(1, q1, "animate", "slerp-animation.svg")       # expect: "slerp-animation.svg"
