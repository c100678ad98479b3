# quatcalc: an exact calculator for quaternions and dual quaternions.
# One static library per stage under src/ (number, algebra, diag, lang, print, repl, cli); the
# dependencies point one way, and only src/number sees Calcium, only src/repl sees readline and
# only src/cli sees CLI11.
cmake_minimum_required(VERSION 3.25)
project(quatcalc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(QUATCALC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUATCALC_FUZZ "Build the libFuzzer target (needs clang)" OFF)
option(QUATCALC_TESTS "Build the tests" ON)

option(QUATCALC_WERROR "Treat warnings as errors (the developers' and CI's builds: scripts/test, scripts/run)" OFF)

add_compile_options(-Wall -Wextra)
if(QUATCALC_WERROR)
  add_compile_options(-Werror)
endif()
if(QUATCALC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(QUATCALC_FUZZ)
  # coverage feedback for libFuzzer in every library; only the fuzz target links the fuzzer
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/Dependencies.cmake)

add_subdirectory(src)
if(QUATCALC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)

include(GNUInstallDirs)
install(TARGETS quatcalc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES man/quatcalc.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
