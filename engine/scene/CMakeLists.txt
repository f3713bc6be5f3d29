# Scenes: YAML files that define a world (yaml-cpp).
add_library(suturesim_scene
  config_error.cpp
  yaml_reader.cpp
  material_fields.cpp
  materials.cpp
  scene_schema.cpp
  scene_overrides.cpp
  scene_obstacles.cpp
  scene_thread_shape.cpp
  scene.cpp
)
target_link_libraries(suturesim_scene PUBLIC suturesim_engine PRIVATE yaml-cpp)
target_compile_options(suturesim_scene PRIVATE ${SUTURESIM_WARNINGS})
