# --rows end to end: a CSV written by Python, read back by Python's csv module and checked with
# numpy (both quaternion orders); a coprocess that waits for each answer; row errors.
find_program(QUATCALC_ROWS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME "rows: pipeline against numpy"
         COMMAND ${QUATCALC_ROWS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.py $<TARGET_FILE:quatcalc>)
add_test(NAME "rows: a coprocess gets each answer before it writes the next row"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/coprocess.sh $<TARGET_FILE:quatcalc>)
add_test(NAME "rows: errors name FILE:LINE:COLUMN and the other rows run"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/errors.sh $<TARGET_FILE:quatcalc>)
set_tests_properties("rows: pipeline against numpy" "rows: a coprocess gets each answer before it writes the next row"
                     "rows: errors name FILE:LINE:COLUMN and the other rows run" PROPERTIES TIMEOUT 120)
