# Renderer: pure geometry and colour mapping, and offscreen EGL renders against expected colours
# and a committed reference image.
suturesim_test(app_render_test
  SOURCES color_cues_test.cpp tube_test.cpp camera_test.cpp tension_render_test.cpp snapshot_test.cpp
          shape_color_test.cpp instrument_cue_render_test.cpp
  LIBS suturesim_render)
