# The Debian packages: built by cpack from this build, checked by lintian, installed with
# dpkg --root into a throwaway root in a temporary directory (never this machine's /usr), used, and
# removed. A package is made from a Release build, so a sanitizer build does not run this test.
# Label package: `ctest -LE 'browser|kernel|package'` runs the core suite without it (README).
if(NOT QUATCALC_SANITIZE)
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE quatcalc_deb_arch OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  add_test(NAME "package: deb"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check-package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
                   ${quatcalc_deb_arch})
  set_tests_properties("package: deb" PROPERTIES TIMEOUT 600 LABELS package)
endif()
