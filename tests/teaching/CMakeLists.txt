# Teaching: KaTeX typesets every LaTeX string quatcalc prints (values and worked steps), and the
# lessons as a person runs them (--lesson on a pseudo-terminal, and with stdin not a terminal).
find_program(QUATCALC_NODE NAMES node nodejs)
set(QUATCALC_KATEX /usr/share/javascript/katex/katex.js)
if(QUATCALC_NODE AND EXISTS ${QUATCALC_KATEX})
  add_test(NAME "teaching: katex typesets every LaTeX string"
           COMMAND ${QUATCALC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/katex_check.js $<TARGET_FILE:quatcalc>
                   ${PROJECT_SOURCE_DIR} ${QUATCALC_KATEX})
else()
  # never a silent skip: the check is part of the suite (scripts/install-deps installs both)
  add_test(NAME "teaching: katex typesets every LaTeX string"
           COMMAND sh -c "echo 'node or KaTeX (Debian: nodejs, libjs-katex) is missing: run scripts/install-deps test' >&2; exit 1")
endif()
# 900 s: 57 s in Release and over 300 s in the ASan build beside two CPU hogs (load 25-30)
set_tests_properties("teaching: katex typesets every LaTeX string" PROPERTIES TIMEOUT 900)

quatcalc_unit_test(test_teaching SOURCES test_lessons.cpp LIBS quatcalc_test_support quatcalc_test_terminal)
add_dependencies(test_teaching quatcalc)
