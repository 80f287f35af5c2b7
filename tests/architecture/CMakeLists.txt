# The layering of the engine is enforced by the build (cmake/EngineLayers.cmake): a layer that
# includes a header of a layer above it, or of one it does not link, fails to compile. Each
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
  "cli app/headless.hpp fails"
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
  "cli render/effect_entry.hpp ok"
  "app cli/options.hpp ok"
  "vk core/log.hpp ok"
  "render vk/device.hpp ok"
  "render assets/asset_source.hpp ok"
  "window render/renderer.hpp ok"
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
  target_link_libraries(${target} PRIVATE crystals_${layer})
  list(APPEND probe_list "${target}:${header}:${expect}")
endforeach()

add_test(NAME architecture_layers_test
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} "-DPROBES=${probe_list}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# It runs the build tool in the build folder: nothing else may run it at the same time.
set_tests_properties(architecture_layers_test PROPERTIES LABELS architecture RUN_SERIAL TRUE)
