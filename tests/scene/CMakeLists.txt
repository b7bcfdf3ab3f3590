shadecheck_add_unit_test(scene_tests
  SOURCES
    scene_files_test.cpp
    mesh_test.cpp
    mesh_file_test.cpp
    matrices_test.cpp
    reader_values_test.cpp
    reader_rules_test.cpp
    reader_lights_test.cpp
    reader_uniforms_test.cpp
    reader_texture_test.cpp
  LIBS shadecheck_scene
)
