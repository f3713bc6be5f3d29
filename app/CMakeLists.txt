# The suturesim executable: a library of its commands (tested in tests/app) and main.cpp.

# Rendering, window, input and video: OpenGL 3.3 core through GLVND (libOpenGL) with EGL for
# headless, GLFW for the window, Dear ImGui (Debian's static libimgui with its GLFW and OpenGL3
# backends), stb for PNG files, the ffmpeg program for video.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# The renderer (app/render): draws world snapshots into any current GL context.
add_library(suturesim_render
  render/color_cues.cpp
  render/snapshot.cpp
  render/shape_color.cpp
  render/tube.cpp
  render/shape_mesh.cpp
  render/camera.cpp
  render/shader.cpp
  render/image.cpp
  render/framebuffer.cpp
  render/egl_context.cpp
  render/renderer.cpp
  render/offscreen.cpp
)
target_link_libraries(suturesim_render PUBLIC suturesim_engine OpenGL::OpenGL OpenGL::EGL PRIVATE PkgConfig::STB yaml-cpp)
target_compile_options(suturesim_render PRIVATE ${SUTURESIM_WARNINGS})
target_compile_definitions(suturesim_render PRIVATE SUTURESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Video encoding through the ffmpeg program (app/video).
add_library(suturesim_video
  video/ffmpeg_encoder.cpp
)
target_link_libraries(suturesim_video PUBLIC suturesim_engine)
target_compile_options(suturesim_video PRIVATE ${SUTURESIM_WARNINGS})

# Input devices to instrument targets (app/input): pure mappings, the UDP pose stream, and the
# targets' hold on the thread.
add_library(suturesim_input
  input/console.cpp
  input/keyboard_mouse.cpp
  input/gamepad.cpp
  input/udp_pose.cpp
  input/target_driver.cpp
)
target_link_libraries(suturesim_input PUBLIC suturesim_exercises)
target_compile_options(suturesim_input PRIVATE ${SUTURESIM_WARNINGS})

add_library(suturesim_app
  cli.cpp
  json_writer.cpp
  atomic_file.cpp
  run_report.cpp
  session.cpp
  headless_video.cpp
  run_command.cpp
  validate_command.cpp
  replay_command.cpp
  bench/bench_case.cpp
  bench/bench_sweep.cpp
  bench/bench_csv.cpp
  bench/bench_plot.cpp
  bench/bench_command.cpp
  window/simulation_loop.cpp
  window/window_session.cpp
  window/ui_panel.cpp
)
target_link_libraries(suturesim_app PUBLIC suturesim_exercises suturesim_scene suturesim_render suturesim_video suturesim_input
  PkgConfig::IMGUI PkgConfig::GLFW3 Threads::Threads)
target_compile_options(suturesim_app PRIVATE ${SUTURESIM_WARNINGS})
target_compile_definitions(suturesim_app PRIVATE SUTURESIM_VERSION="${PROJECT_VERSION}")

add_executable(suturesim main.cpp)
target_link_libraries(suturesim PRIVATE suturesim_app)
target_compile_options(suturesim PRIVATE ${SUTURESIM_WARNINGS})
# The shaders travel with the binary: found at run time in shaders/ next to it.
add_custom_command(TARGET suturesim POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:suturesim>/shaders)
