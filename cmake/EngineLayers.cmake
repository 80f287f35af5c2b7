# crystals_add_layer(<name> SOURCES <files...> [LAYERS <lower layers...>] [PUBLIC_LIBS <libs...>]
#                    [PRIVATE_LIBS <libs...>])
#
# One engine layer: the static library crystals_<name> built from engine/<name>/. The build
# enforces the layering two ways:
# - A layer may only name layers already added (engine/CMakeLists.txt adds them bottom-up), so
#   dependencies run one way and cannot form a cycle.
# - A layer's headers are reachable only as "<name>/header.hpp" through an include root of its
#   own, ${CMAKE_BINARY_DIR}/layers/<name>, holding one link to engine/<name>. A library sees
#   the roots of itself and of the layers it links, so an include of a layer above it (or of
#   one it does not name) fails to compile: tests/architecture checks that it does.
function(crystals_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LAYERS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "crystals_add_layer(${name}): unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  get_property(added GLOBAL PROPERTY CRYSTALS_LAYERS_ADDED)
  foreach(lower IN LISTS ARG_LAYERS)
    if(NOT lower IN_LIST added)
      message(FATAL_ERROR "engine layer '${name}' uses '${lower}', which is not a layer below it "
                          "(layers so far, bottom-up: ${added})")
    endif()
  endforeach()

  set(root ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${name} SYMBOLIC)

  add_library(crystals_${name} STATIC ${ARG_SOURCES})
  target_include_directories(crystals_${name} PUBLIC ${root})
  list(TRANSFORM ARG_LAYERS PREPEND crystals_ OUTPUT_VARIABLE lower_targets)
  target_link_libraries(crystals_${name} PUBLIC crystals_options ${lower_targets} ${ARG_PUBLIC_LIBS}
                                         PRIVATE ${ARG_PRIVATE_LIBS})
  set_property(GLOBAL APPEND PROPERTY CRYSTALS_LAYERS_ADDED ${name})
endfunction()
