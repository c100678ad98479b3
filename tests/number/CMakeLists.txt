quatcalc_unit_test(test_number SOURCES test_number.cpp test_number_functions.cpp test_number_print.cpp
                   test_number_balls.cpp test_symbolic.cpp
                   LIBS quatcalc_number quatcalc_print)
