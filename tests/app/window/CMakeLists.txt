# The window under Xvfb: it opens, draws frames with the panel, takes a screenshot and exits.
suturesim_test(app_window_test
  SOURCES window_test.cpp
  LIBS suturesim_render)
target_compile_definitions(app_window_test PRIVATE SUTURESIM_BINARY="$<TARGET_FILE:suturesim>")
add_dependencies(app_window_test suturesim)

# The physics loop alone (no window): recording a session.
suturesim_test(app_simulation_loop_test
  SOURCES simulation_loop_test.cpp
  LIBS suturesim_app)
