add_executable(bench_thread_step thread_step_bench.cpp)
target_link_libraries(bench_thread_step PRIVATE suturesim_engine benchmark::benchmark benchmark::benchmark_main)
target_compile_options(bench_thread_step PRIVATE ${SUTURESIM_WARNINGS})

add_executable(bench_knot_step knot_step_bench.cpp)
target_link_libraries(bench_knot_step PRIVATE suturesim_scene suturesim_engine benchmark::benchmark benchmark::benchmark_main)
target_compile_options(bench_knot_step PRIVATE ${SUTURESIM_WARNINGS})
