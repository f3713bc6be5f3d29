suturesim_test(engine_math_test
  SOURCES math/so3_test.cpp math/bezier_test.cpp
  LIBS suturesim_engine)
suturesim_test(engine_thread_test
  SOURCES thread/beam_element_test.cpp thread/length_constraint_test.cpp
  LIBS suturesim_engine)
suturesim_test(engine_solver_test
  SOURCES solver/block_tridiagonal_test.cpp solver/statics_test.cpp solver/dynamics_test.cpp
          solver/friction_test.cpp solver/contact_step_test.cpp
          solver/updated_cholesky_test.cpp solver/plectoneme_test.cpp solver/knot_test.cpp
          solver/shape_mount_test.cpp
  LIBS suturesim_engine suturesim_scene)
suturesim_test(engine_collision_test
  SOURCES collision/closest_point_test.cpp
          collision/mesh_contact_test.cpp
  LIBS suturesim_engine)
suturesim_test(engine_topology_test
  SOURCES topology/writhe_test.cpp topology/knot_diagram_test.cpp topology/knot_invariants_test.cpp
          topology/surgical_knot_test.cpp
  LIBS suturesim_engine)
add_subdirectory(scene)
suturesim_test(engine_rigid_test
  SOURCES rigid/grasp_test.cpp rigid/release_test.cpp rigid/jaw_wrap_test.cpp rigid/cut_test.cpp
          rigid/moving_contact_test.cpp rigid/instrument_test.cpp rigid/needle_test.cpp
          rigid/instrument_collision_test.cpp rigid/pinch_test.cpp rigid/jaw_torque_test.cpp
  LIBS suturesim_engine)
suturesim_test(engine_xpbd_test
  SOURCES xpbd/cosserat_rod_test.cpp
  LIBS suturesim_engine)
