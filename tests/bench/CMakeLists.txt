# Benchmarks: built with the project, run by scripts/bench.sh, not by CTest.
add_executable(bench_plant bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE raisc_core)
set_target_properties(bench_plant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_executable(bench_controllers bench_controllers.cpp)
target_link_libraries(bench_controllers PRIVATE raisc_core)
set_target_properties(bench_controllers PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
