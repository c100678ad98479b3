quatcalc_unit_test(test_eval SOURCES test_eval.cpp test_toolkit.cpp test_limits.cpp test_read_back.cpp
                   test_closed_forms.cpp test_read_back_rotations.cpp test_symbols.cpp test_teaching.cpp
                   test_next_lesson.cpp LIBS quatcalc_eval quatcalc_print quatcalc_test_scratch)
