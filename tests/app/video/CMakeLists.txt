# Headless video and screenshots through the built executable, read back with ffprobe.
suturesim_test(app_video_test
  SOURCES video_test.cpp
  LIBS suturesim_video suturesim_render)
target_compile_definitions(app_video_test PRIVATE SUTURESIM_BINARY="$<TARGET_FILE:suturesim>")
add_dependencies(app_video_test suturesim)
