# Input devices: the UDP pose stream on loopback, console clutch and scaling, keyboard, mouse and
# gamepad mappings on synthetic events, and the targets' hold on the thread.
suturesim_test(app_input_test
  SOURCES udp_pose_test.cpp console_test.cpp keyboard_mouse_test.cpp gamepad_test.cpp target_driver_test.cpp
  LIBS suturesim_input)
