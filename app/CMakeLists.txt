# The suturesim executable: a library of its commands (tested in tests/app) and main.cpp.
add_library(suturesim_app
  cli.cpp
  json_writer.cpp
  atomic_file.cpp
  run_report.cpp
  run_command.cpp
  validate_command.cpp
)
target_link_libraries(suturesim_app PUBLIC suturesim_scene)
target_compile_options(suturesim_app PRIVATE ${SUTURESIM_WARNINGS})
target_compile_definitions(suturesim_app PRIVATE SUTURESIM_VERSION="${PROJECT_VERSION}")

add_executable(suturesim main.cpp)
target_link_libraries(suturesim PRIVATE suturesim_app)
target_compile_options(suturesim PRIVATE ${SUTURESIM_WARNINGS})
