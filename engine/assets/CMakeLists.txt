crystals_add_layer(assets SOURCES asset_source.cpp asset_names.cpp asset_export.cpp LAYERS core files res)
# The embedded archive: the generated meshes and sky, the baked programs, the effects' vertex
# stage source.
resgen_add_archive(crystals_assets NAME crystals_assets BASE_DIR ${CMAKE_BINARY_DIR}/archive
  FILES ${CRYSTALS_ASSET_FILES} ${CRYSTALS_PROGRAM_FILES} ${CRYSTALS_SOURCE_FILES}
  DEPENDS crystals_generated_assets crystals_programs)
