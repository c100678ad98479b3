quatcalc_unit_test(test_algebra SOURCES test_algebra.cpp test_algebra_properties.cpp test_rotation.cpp test_symbolic_identities.cpp test_op_counts.cpp
                   LIBS quatcalc_algebra quatcalc_print)
