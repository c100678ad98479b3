# Finds every dependency explicitly; a missing one stops configuration with the Debian package
# that provides it (scripts/install-deps build installs them all).

function(quatcalc_require_header var header package)
  find_path(${var} NAMES ${header})
  if(NOT ${var})
    message(FATAL_ERROR "quatcalc: ${header} not found; install the Debian package ${package} "
                        "(scripts/install-deps build does it)")
  endif()
endfunction()

function(quatcalc_require_library var name package)
  find_library(${var} NAMES ${name})
  if(NOT ${var})
    message(FATAL_ERROR "quatcalc: library ${name} not found; install the Debian package ${package} "
                        "(scripts/install-deps build does it)")
  endif()
endfunction()

# FLINT with Calcium, Arb and Antic, and what they stand on. FLINT 3 holds the other three (one
# library, headers under <flint/>); FLINT 2.9 with Calcium 0.4 (Debian 12) has four libraries, and
# Calcium's headers include <flint.h> and <arb.h> without a prefix. src/number/calcium_access.hpp
# is the one header that includes them, for either. CMAKE_PREFIX_PATH may name another FLINT (an
# unpacked tree: scripts/check-flint3).
quatcalc_require_header(FLINT_INCLUDE_DIR flint/flint.h libflint-dev)
quatcalc_require_header(GMP_INCLUDE_DIR gmp.h libgmp-dev)
quatcalc_require_header(MPFR_INCLUDE_DIR mpfr.h libmpfr-dev)
quatcalc_require_library(FLINT_LIBRARY flint libflint-dev)
quatcalc_require_library(GMP_LIBRARY gmp libgmp-dev)
quatcalc_require_library(MPFR_LIBRARY mpfr libmpfr-dev)
file(STRINGS ${FLINT_INCLUDE_DIR}/flint/flint.h quatcalc_flint_major REGEX "^#define __FLINT_VERSION [0-9]+")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" QUATCALC_FLINT_MAJOR "${quatcalc_flint_major}")
if(NOT QUATCALC_FLINT_MAJOR MATCHES "^[0-9]+$")
  message(FATAL_ERROR "quatcalc: no __FLINT_VERSION in ${FLINT_INCLUDE_DIR}/flint/flint.h")
endif()
add_library(quatcalc_calcium INTERFACE)
if(QUATCALC_FLINT_MAJOR GREATER_EQUAL 3)
  foreach(part CALCIUM ARB ANTIC)
    set(${part}_LIBRARY "")  # within libflint
  endforeach()
  target_include_directories(quatcalc_calcium SYSTEM INTERFACE ${FLINT_INCLUDE_DIR})
else()
  quatcalc_require_header(CALCIUM_INCLUDE_DIR calcium/ca.h libcalcium-dev)
  quatcalc_require_header(ARB_INCLUDE_DIR arb.h libflint-arb-dev)
  quatcalc_require_header(ANTIC_INCLUDE_DIR antic/nf.h libantic-dev)
  quatcalc_require_library(CALCIUM_LIBRARY calcium libcalcium-dev)
  quatcalc_require_library(ARB_LIBRARY flint-arb libflint-arb-dev)
  quatcalc_require_library(ANTIC_LIBRARY antic libantic-dev)
  target_include_directories(quatcalc_calcium SYSTEM INTERFACE ${FLINT_INCLUDE_DIR} ${CALCIUM_INCLUDE_DIR}
                             ${FLINT_INCLUDE_DIR}/flint ${ARB_INCLUDE_DIR})
endif()
message(STATUS "quatcalc: FLINT ${QUATCALC_FLINT_MAJOR}.x (${FLINT_LIBRARY})")
target_link_libraries(quatcalc_calcium INTERFACE ${CALCIUM_LIBRARY} ${ANTIC_LIBRARY} ${ARB_LIBRARY}
                      ${FLINT_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY})

find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "quatcalc: Eigen 3.4 not found; install the Debian package libeigen3-dev")
endif()

quatcalc_require_header(READLINE_INCLUDE_DIR readline/readline.h libreadline-dev)
quatcalc_require_library(READLINE_LIBRARY readline libreadline-dev)

find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  quatcalc_require_header(CLI11_INCLUDE_DIR CLI/CLI.hpp libcli11-dev)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

if(QUATCALC_TESTS)
  find_package(Catch2 2 QUIET)
  if(NOT Catch2_FOUND)
    message(FATAL_ERROR "quatcalc: Catch2 v2 not found; install the Debian package catch2 "
                        "(scripts/install-deps test does it), or configure with -DQUATCALC_TESTS=OFF")
  endif()
endif()
