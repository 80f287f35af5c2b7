# Tests of the generated assets. The mesh and sky tests read the build's own outputs (under
# ${CMAKE_BINARY_DIR}/archive); the generator test runs crystals-assetgen itself into temporary
# folders (determinism, error handling), so it stays out of the slower sanitizer run.
list(JOIN CRYSTALS_ASSET_FILES "," asset_file_list)
set(asset_definitions
  CRYSTALS_ARCHIVE_DIR="${CMAKE_BINARY_DIR}/archive"
  CRYSTALS_ASSET_FILES="${asset_file_list}"
)

crystals_add_gtest(assets_mesh_test
  SOURCES mesh_test.cpp
  LIBS glm::glm tinyobjloader::tinyobjloader crystals_scene
  ASAN
)
# The engine's OBJ reader on texts of the test's own.
crystals_add_gtest(assets_obj_reader_test SOURCES obj_reader_test.cpp LIBS crystals_scene ASAN)
crystals_add_gtest(assets_skybox_test
  SOURCES skybox_test.cpp
  LIBS glm::glm stb
)
crystals_add_gtest(assets_generator_test
  SOURCES generator_test.cpp
  LIBS crystals_test_process
)
foreach(test assets_mesh_test assets_skybox_test assets_generator_test)
  target_compile_definitions(${test} PRIVATE ${asset_definitions})
  add_dependencies(${test} crystals_generated_assets)
endforeach()
target_compile_definitions(assets_generator_test PRIVATE
  CRYSTALS_ASSETGEN="$<TARGET_FILE:crystals-assetgen>")
