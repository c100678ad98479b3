quatcalc_unit_test(test_eval SOURCES test_eval.cpp LIBS quatcalc_eval quatcalc_print)
