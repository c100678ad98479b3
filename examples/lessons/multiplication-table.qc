# The multiplication table of 1, i, j, k, and why the order of a product matters
# Hamilton (1843): i² = j² = k² = ijk = −1. Each line is one entry of the table.
i * i                        # expect: (-1, (0, 0, 0))
i * j                        # expect: (0, (0, 0, 1))
j * i                        # expect: (0, (0, 0, -1))
