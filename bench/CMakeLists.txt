# Benchmarks: built with the project, run by hand (bench/run), never asserted in tests.
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE quatcalc_algebra quatcalc_print)

add_executable(bench_measure measure.cpp)

add_executable(bench_budget bench_budget.cpp)
target_link_libraries(bench_budget PRIVATE quatcalc_algebra quatcalc_print)

add_executable(bench_teaching bench_teaching.cpp)
target_link_libraries(bench_teaching PRIVATE quatcalc_eval)
