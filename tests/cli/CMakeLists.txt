quatcalc_unit_test(test_cli SOURCES test_cli.cpp LIBS quatcalc_test_support)
add_dependencies(test_cli quatcalc)
