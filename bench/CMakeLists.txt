# Benchmarks: built with the project, run by hand (bench/run), never asserted in tests.
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE quatcalc_algebra quatcalc_print)

add_executable(bench_measure measure.cpp)

add_executable(bench_budget bench_budget.cpp)
target_link_libraries(bench_budget PRIVATE quatcalc_algebra quatcalc_print)

# The start-up floor (bench/startup): an empty main() that loads what quatcalc loads.
add_executable(bench_startup_floor startup_floor.cpp)
target_link_libraries(bench_startup_floor PRIVATE -Wl,--no-as-needed ${CALCIUM_LIBRARY} ${ANTIC_LIBRARY} ${ARB_LIBRARY}
                      ${FLINT_LIBRARY} ${GMP_LIBRARY} ${READLINE_LIBRARY})
# ... and the same without GNU readline (which only the interactive session uses): the FLINT stack alone.
add_executable(bench_startup_floor_core startup_floor.cpp)
target_link_libraries(bench_startup_floor_core PRIVATE -Wl,--no-as-needed ${CALCIUM_LIBRARY} ${ANTIC_LIBRARY}
                      ${ARB_LIBRARY} ${FLINT_LIBRARY} ${GMP_LIBRARY})
add_executable(bench_symbols bench_symbols.cpp)
target_link_libraries(bench_symbols PRIVATE quatcalc_eval quatcalc_print)
add_executable(bench_teaching bench_teaching.cpp)
target_link_libraries(bench_teaching PRIVATE quatcalc_eval)
