# CLI tests: the argument parser, the JSON report writer, and the built executable itself.
suturesim_test(app_cli_test
  SOURCES cli_test.cpp exercise_cli_test.cpp json_writer_test.cpp run_report_test.cpp
  LIBS suturesim_app)
target_compile_definitions(app_cli_test PRIVATE SUTURESIM_BINARY="$<TARGET_FILE:suturesim>")
add_dependencies(app_cli_test suturesim)

add_subdirectory(render)
add_subdirectory(video)
add_subdirectory(window)
add_subdirectory(input)

# The speed against accuracy bench (in process, and the executable's bench command).
suturesim_test(app_bench_test
  SOURCES bench/bench_test.cpp
  LIBS suturesim_app)
target_compile_definitions(app_bench_test PRIVATE SUTURESIM_BINARY="$<TARGET_FILE:suturesim>")
add_dependencies(app_bench_test suturesim)
