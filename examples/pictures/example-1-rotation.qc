# The lecture's Example 1 as a picture: q turns x = (1, 0, 0) by π/2 about (1/√2, 0, 1/√2).
# draw(q, x, FILE) writes the unit sphere, the world frame (thin), the rotated frame (thick; x red,
# y green, z blue), the axis (black), the arc θ, and x (orange) going to R(x) (purple).
# Run from this folder: quatcalc example-1-rotation.qc writes example-1-rotation.svg here.

q = rot([1/√2, 0, 1/√2], π/2)
R(q, [1, 0, 0])                                         # expect: (1/2, 1/√2, 1/2)
draw(q, [1, 0, 0], "example-1-rotation.svg")            # expect: "example-1-rotation.svg"
