# The manual page: linted by groff, checked against the binary's own lists of options,
# functions, constants and :commands, and its examples run through the real binary (as jq runs
# its manual's). check-man.sh says how each check works; it is POSIX sh, sed and awk.
set(quatcalc_man_page ${PROJECT_SOURCE_DIR}/man/quatcalc.1)
foreach(check lint coverage examples)
  add_test(NAME "man: ${check}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check-man.sh ${check} $<TARGET_FILE:quatcalc>
                   ${quatcalc_man_page} ${PROJECT_SOURCE_DIR})
  # 77: lint found no groff (Debian: groff-base, which scripts/install-deps installs)
  # 600 s: the examples took over 120 s in the ASan build beside two CPU hogs (load 25-30)
  set_tests_properties("man: ${check}" PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
