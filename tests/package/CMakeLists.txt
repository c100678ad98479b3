# The Debian packages: built by cpack from this build, checked by lintian, installed with dpkg
# on this machine (the tests run as root), used, and removed. A package is made from a Release
# build, so a sanitizer build does not run this test.
if(NOT QUATCALC_SANITIZE)
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE quatcalc_deb_arch OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  add_test(NAME "package: deb"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check-package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
                   ${quatcalc_deb_arch})
  # dpkg takes its lock, and /usr/bin/quatcalc is the machine's for the test's length
  set_tests_properties("package: deb" PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 RESOURCE_LOCK dpkg)
endif()
