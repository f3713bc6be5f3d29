# Scene loader tests.
suturesim_test(engine_scene_test
  SOURCES scene_test.cpp scene_contact_test.cpp materials_test.cpp config_error_test.cpp
  LIBS suturesim_scene)
