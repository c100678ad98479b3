# Finds every dependency explicitly; a missing one stops configuration with the Debian package
# that provides it (scripts/install-deps installs them all).

function(quatcalc_require_header var header package)
  find_path(${var} NAMES ${header})
  if(NOT ${var})
    message(FATAL_ERROR "quatcalc: ${header} not found; install the Debian package ${package} "
                        "(scripts/install-deps does it)")
  endif()
endfunction()

function(quatcalc_require_library var name package)
  find_library(${var} NAMES ${name})
  if(NOT ${var})
    message(FATAL_ERROR "quatcalc: library ${name} not found; install the Debian package ${package} "
                        "(scripts/install-deps does it)")
  endif()
endfunction()

# FLINT's Calcium and what it stands on.
quatcalc_require_header(CALCIUM_INCLUDE_DIR calcium/ca.h libcalcium-dev)
quatcalc_require_header(FLINT_INCLUDE_DIR flint/flint.h libflint-dev)
quatcalc_require_header(ARB_INCLUDE_DIR arb.h libflint-arb-dev)
quatcalc_require_header(ANTIC_INCLUDE_DIR antic/nf.h libantic-dev)
quatcalc_require_header(GMP_INCLUDE_DIR gmp.h libgmp-dev)
quatcalc_require_header(MPFR_INCLUDE_DIR mpfr.h libmpfr-dev)
quatcalc_require_library(CALCIUM_LIBRARY calcium libcalcium-dev)
quatcalc_require_library(FLINT_LIBRARY flint libflint-dev)
quatcalc_require_library(ARB_LIBRARY flint-arb libflint-arb-dev)
quatcalc_require_library(ANTIC_LIBRARY antic libantic-dev)
quatcalc_require_library(GMP_LIBRARY gmp libgmp-dev)
quatcalc_require_library(MPFR_LIBRARY mpfr libmpfr-dev)
add_library(quatcalc_calcium INTERFACE)
# Calcium's headers include <flint.h> and <arb.h> without a prefix.
target_include_directories(quatcalc_calcium SYSTEM INTERFACE ${CALCIUM_INCLUDE_DIR}
                           ${FLINT_INCLUDE_DIR}/flint ${ARB_INCLUDE_DIR})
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
    message(FATAL_ERROR "quatcalc: Catch2 v2 not found; install the Debian package catch2")
  endif()
endif()
