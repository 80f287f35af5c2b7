# The GL 3.3 programs (scene/, post/, overlay/), the glslbake tool (glslbake/) that compiles them
# with the engine layer glsl, and the built-in programs baked into
# ${CMAKE_BINARY_DIR}/archive/programs/ at build time.

# glslbake, the build's tool: one GL program to SPIR-V and its reflection (engine/glsl/).
add_executable(glslbake glslbake/main.cpp)
crystals_use_layers(glslbake LAYERS core files glsl bake)
target_link_libraries(glslbake PRIVATE crystals_options)

# crystals_program(NAME VERT FRAG): one baked program; sources relative to this directory.
# glslbake runs from the top source directory, so messages read "shaders/scene/crystal.frag:12: ...".
set(program_dir ${CMAKE_BINARY_DIR}/archive/programs)
set(program_files)
set(program_outputs)
function(crystals_program name vert frag)
  set(outputs ${program_dir}/${name}.vert.spv ${program_dir}/${name}.frag.spv
              ${program_dir}/${name}.reflect)
  file(RELATIVE_PATH vert_path ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${vert})
  file(RELATIVE_PATH frag_path ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${frag})
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND glslbake --name ${name} --vert ${vert_path} --frag ${frag_path} --out-dir
            ${program_dir}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${vert} ${CMAKE_CURRENT_SOURCE_DIR}/${frag} glslbake
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    COMMENT "Baking GLSL program ${name}"
    VERBATIM)
  set(program_outputs ${program_outputs} ${outputs} PARENT_SCOPE)
  set(program_files ${program_files} programs/${name}.vert.spv programs/${name}.frag.spv
                    programs/${name}.reflect PARENT_SCOPE)
endfunction()

crystals_program(crystal scene/crystal.vert scene/crystal.frag)
crystals_program(skybox scene/skybox.vert scene/skybox.frag)
# The overlay's draw lists (render/passes/overlay_pass): 2D triangles textured by the font atlas.
crystals_program(overlay overlay/overlay.vert overlay/overlay.frag)
# The built-in post-processing effects, in the order --help lists them: the one list that names
# them (the engine's render/programs/builtin_effects.cpp is generated from it).
set(CRYSTALS_BUILTIN_EFFECTS copy invert blur)
foreach(effect IN LISTS CRYSTALS_BUILTIN_EFFECTS)
  crystals_program(${effect} post/fullscreen.vert post/${effect}.frag)
endforeach()
set(CRYSTALS_BUILTIN_EFFECTS ${CRYSTALS_BUILTIN_EFFECTS} PARENT_SCOPE)

add_custom_target(crystals_programs ALL DEPENDS ${program_outputs})

# The vertex stage of every effect, as GLSL source: user effects (--effect) are compiled at run
# time against it. configure_file re-runs CMake when the source changes.
configure_file(post/fullscreen.vert ${CMAKE_BINARY_DIR}/archive/sources/post/fullscreen.vert
               COPYONLY)
set(CRYSTALS_SOURCE_FILES sources/post/fullscreen.vert PARENT_SCOPE)

# Paths relative to ${CMAKE_BINARY_DIR}/archive.
set(CRYSTALS_PROGRAM_FILES ${program_files} PARENT_SCOPE)
set(CRYSTALS_SHADER_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
