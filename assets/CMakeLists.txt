# The generated assets: crystals-assetgen writes the meshes and the sky cube map into
# ${CMAKE_BINARY_DIR}/archive at build time (nothing binary is committed). The command reruns only
# when the generator changes, since its output depends on nothing else.
add_executable(crystals-assetgen
  crystals-assetgen/main.cpp
  crystals-assetgen/mesh.cpp
  crystals-assetgen/gem_mesh.cpp
  crystals-assetgen/stellated_dodecahedron.cpp
  crystals-assetgen/torus_knot.cpp
  crystals-assetgen/cube_mesh.cpp
  crystals-assetgen/noise.cpp
  crystals-assetgen/sky_cubemap.cpp
  crystals-assetgen/obj_writer.cpp
  crystals-assetgen/output.cpp
)
target_link_libraries(crystals-assetgen PRIVATE crystals_options crystals_files crystals_scene glm::glm stb
                                                Threads::Threads)
# The same bytes on every machine: no contraction into fused multiply-adds (which some targets
# do by default and which rounds differently).
target_compile_options(crystals-assetgen PRIVATE -ffp-contract=off)
# It runs on every clean build: at the sanitize preset's -O0 the sky alone took 32 s of the
# suite. At -O2 (the last -O wins), still sanitized, it writes the same bytes.
if(CRYSTALS_SANITIZE OR CRYSTALS_FUZZ)
  target_compile_options(crystals-assetgen PRIVATE -O2)
endif()

set(asset_files
  meshes/emerald.obj
  meshes/polyhedron.obj
  meshes/torus_knot.obj
  meshes/skybox_cube.obj
  textures/skybox/right.png
  textures/skybox/left.png
  textures/skybox/top.png
  textures/skybox/bottom.png
  textures/skybox/front.png
  textures/skybox/back.png
)
set(asset_dir ${CMAKE_BINARY_DIR}/archive)
list(TRANSFORM asset_files PREPEND ${asset_dir}/ OUTPUT_VARIABLE asset_outputs)
add_custom_command(
  OUTPUT ${asset_outputs}
  COMMAND crystals-assetgen ${asset_dir}
  DEPENDS crystals-assetgen
  COMMENT "Generating meshes and the sky cube map into ${asset_dir}"
  VERBATIM
)
add_custom_target(crystals_generated_assets ALL DEPENDS ${asset_outputs})

# Paths relative to ${CMAKE_BINARY_DIR}/archive, for the archive that packs them.
set(CRYSTALS_ASSET_FILES ${asset_files} PARENT_SCOPE)
set(CRYSTALS_ASSET_DIR ${asset_dir} PARENT_SCOPE)
