# The multiplication table of 1, i, j, k (row times column), Hamilton's convention:
# i·i = j·j = k·k = −1, i·j = k, j·k = i, k·i = j, and the reversed products change sign.
:notation sum

1*1   # expect: 1
1*i   # expect: i
1*j   # expect: j
1*k   # expect: k
i*1   # expect: i
i*i   # expect: -1
i*j   # expect: k
i*k   # expect: -j
j*1   # expect: j
j*i   # expect: -k
j*j   # expect: -1
j*k   # expect: i
k*1   # expect: k
k*i   # expect: j
k*j   # expect: -i
k*k   # expect: -1

# the pair form (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) gives the same products
:notation pair
(0, [1, 0, 0]) * (0, [0, 1, 0])     # expect: (0, (0, 0, 1))
(2, [1, 0, 0]) * (3, [0, 1, 0])     # expect: (6, (3, 2, 1))
(2 + i) * (3 + j)                   # expect: (6, (3, 2, 1))

# sum, norm, conjugate and inverse of q = 1 + 2i + 3j + 4k
q = 1 + 2i + 3j + 4k
q                                   # expect: (1, (2, 3, 4))
q + (1, [1, 1, 1])                  # expect: (2, (3, 4, 5))
norm2(q)                            # expect: 30
norm(q)                             # expect: √30
conj(q)                             # expect: (1, (-2, -3, -4))
inv(q)                              # expect: (1/30, (-1/15, -1/10, -2/15))
q * inv(q)                          # expect: (1, (0, 0, 0))
:notation sum
q                                   # expect: 1 + 2 i + 3 j + 4 k
inv(q)                              # expect: 1/30 - 1/15 i - 1/10 j - 2/15 k
4k                                  # expect: 4 k
