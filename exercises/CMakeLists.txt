# Exercise modules: targets and scripted trajectories, recordings, exercise configs and geometry,
# metrics. Above the engine, below the app; no OpenGL.
add_library(suturesim_exercises
  instrument_target.cpp
  trajectory.cpp
  recording.cpp
  asset_files.cpp
  needle.cpp
  frs_dome_knot/dome_geometry.cpp
  frs_dome_knot/dome_mesh.cpp
  frs_dome_knot/dome_files.cpp
  frs_dome_knot/config.cpp
  frs_dome_knot/world_builder.cpp
  frs_dome_knot/knot_progress.cpp
  frs_dome_knot/knot_observer.cpp
  frs_dome_knot/instrument_obstacles.cpp
  frs_dome_knot/exercise.cpp
  exercise_config.cpp
  metrics.cpp
  world_metrics.cpp
)
target_link_libraries(suturesim_exercises PUBLIC suturesim_engine suturesim_scene PRIVATE yaml-cpp)
target_compile_options(suturesim_exercises PRIVATE ${SUTURESIM_WARNINGS})
# The engine version a recording names: the release and what decides its rounding (compiler and
# instruction set), so a replay on a build that rounds otherwise is warned that hashes may differ.
target_compile_definitions(suturesim_exercises PRIVATE SUTURESIM_VERSION="${PROJECT_VERSION}"
  SUTURESIM_COMPILER="${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}" SUTURESIM_ISA="${SUTURESIM_ISA}")
