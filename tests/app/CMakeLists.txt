# CLI tests: the argument parser, the JSON report writer, and the built executable itself.
suturesim_test(app_cli_test
  SOURCES cli_test.cpp json_writer_test.cpp run_report_test.cpp
  LIBS suturesim_app)
target_compile_definitions(app_cli_test PRIVATE SUTURESIM_BINARY="$<TARGET_FILE:suturesim>")
add_dependencies(app_cli_test suturesim)

add_subdirectory(render)
add_subdirectory(video)
add_subdirectory(window)
add_subdirectory(input)
