# The layering of the engine is enforced by the build (cmake/EngineLayers.cmake): a layer that
# includes a header of a layer above it, or of one it does not name (even one below it that a
# named layer links), fails to compile. Each
# probe is one source file including one header, compiled as a layer's code would be; the test
# builds every probe and checks that the allowed ones compile and the forbidden ones fail for
# that header. A probe is "LAYER INCLUDED_HEADER ok|fails".
set(probes
  "core scene/camera.hpp fails"
  "vk render/renderer.hpp fails"
  "vk window/window.hpp fails"
  "scene vk/device.hpp fails"
  "io render/targets.hpp fails"
  "assets scene/scene.hpp fails"
  "render window/window.hpp fails"
  "render cli/options.hpp fails"
  "window cli/options.hpp fails"
  "cli app/headless/headless.hpp fails"
  "cli window/window.hpp fails"
  "res io/png.hpp fails"
  "files res/archive.hpp fails"
  "files io/png.hpp fails"
  "core files/output.hpp fails"
  "glsl res/archive.hpp fails"
  "core res/archive.hpp fails"
  "scene glsl/program.hpp fails"
  "io glsl/program.hpp fails"
  "glsl bake/baked_program.hpp fails"
  "render bake/baked_program.hpp fails"
  "compare render/renderer.hpp fails"
  "io compare/image_compare.hpp fails"
  "compare io/png.hpp ok"
  "io files/output.hpp ok"
  "files core/error.hpp ok"
  "res files/read.hpp ok"
  "assets res/archive.hpp ok"
  "render glsl/program.hpp ok"
  "bake res/entry_name.hpp ok"
  "cli render/programs/effect_entry.hpp ok"
  "app cli/options.hpp ok"
  "vk core/log.hpp ok"
  "render vk/device.hpp ok"
  "render assets/asset_source.hpp ok"
  "window render/renderer.hpp fails"
  "render present/present_frames.hpp fails"
  "window present/x11_frames.hpp fails"
  "cli present/window_output.hpp fails"
  "present app/window/window_app.hpp fails"
  "present render/renderer.hpp ok"
  "present cli/options.hpp ok"
  "present window/window.hpp ok"
  "res core/error.hpp ok"
  "render files/read.hpp ok"
  "assets files/output.hpp ok"
  "res vk/device.hpp fails"
  "window scene/scene.hpp fails"
  "app window/window.hpp ok")

set(probe_list)
foreach(probe IN LISTS probes)
  string(REPLACE " " ";" fields "${probe}")
  list(GET fields 0 layer)
  list(GET fields 1 header)
  list(GET fields 2 expect)
  string(MAKE_C_IDENTIFIER "layer_probe_${layer}_${header}" target)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  add_library(${target} OBJECT EXCLUDE_FROM_ALL ${source})
  # Compiled as the layer's own code: it sees the roots of the layer and of what it names.
  target_link_libraries(${target} PRIVATE crystals_${layer})
  get_property(names GLOBAL PROPERTY CRYSTALS_LAYER_NAMES_${layer})
  crystals_see_layers(${target} ${layer} ${names})
  list(APPEND probe_list "${target}:${header}:${expect}")
endforeach()

add_test(NAME architecture_layers_test
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} "-DPROBES=${probe_list}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# It runs the build tool in the build folder: nothing else may run it at the same time.
set_tests_properties(architecture_layers_test PROPERTIES LABELS architecture RUN_SERIAL TRUE)

# docs/architecture.md against the build: every layer's names, every folder of engine/ and tests/.
add_test(NAME architecture_document_test
         COMMAND ${CMAKE_COMMAND} -DLINKS=${CMAKE_BINARY_DIR}/layers/links.txt
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/architecture.md -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_document.cmake)
set_tests_properties(architecture_document_test PROPERTIES LABELS architecture)
