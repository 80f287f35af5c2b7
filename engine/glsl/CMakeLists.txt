# GL 3.3 GLSL to SPIR-V through glslang, with reflection of the default uniform block and the
# samplers: the engine's run-time compiles, glslbake and resgen bake.
set(glsl_sources
  compile.cpp
  compile_log.cpp
  expansion_bound.cpp
  gl_compile_check.cpp
  glslang_process.cpp
  interface_check.cpp
  io_mapping.cpp
  linked_program.cpp
  preprocessor_tokens.cpp
  reflection.cpp
  reflection_check.cpp
  reflection_text.cpp
  spirv_generation.cpp
  spirv_interface.cpp
  spirv_types.cpp
  spirv_validation.cpp
  std140_layout.cpp)
crystals_add_layer(glsl
  SOURCES ${glsl_sources}
  PRIVATE_LIBS glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
               SPIRV-Tools-static Threads::Threads)

if(CRYSTALS_SANITIZE OR CRYSTALS_FUZZ)
  # glslang is built without RTTI: UBSan's vptr check would need its classes' typeinfo.
  set_source_files_properties(compile.cpp gl_compile_check.cpp linked_program.cpp reflection.cpp
                              spirv_generation.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
