add_library(shadecheck_scene
  mesh.cpp
  mesh_file.cpp
  scene.cpp
  scene_reader.cpp
  table_reader.cpp
  scene_tables.cpp
  light_tables.cpp
  transform_tables.cpp
  binding_tables.cpp
  extreme_tables.cpp
  upload_tables.cpp
  texture_tables.cpp
  texture_file.cpp
)
target_include_directories(shadecheck_scene PUBLIC ${PROJECT_SOURCE_DIR})
find_package(assimp REQUIRED)  # libassimp-dev: meshes from files ([geometry] shape = "mesh")
target_link_libraries(shadecheck_scene PUBLIC shadecheck_report glm::glm tomlplusplus::tomlplusplus
                                       PRIVATE assimp::assimp PNG::PNG)
shadecheck_target_warnings(shadecheck_scene)
