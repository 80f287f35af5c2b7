# crystals_add_layer(<name> SOURCES <files...> [LAYERS <lower layers...>] [PUBLIC_LIBS <libs...>]
#                    [PRIVATE_LIBS <libs...>])
#
# One engine layer: the static library crystals_<name> built from engine/<name>/. The build
# enforces the layering three ways:
# - A layer may only name layers already added (engine/CMakeLists.txt adds them bottom-up), so
#   dependencies run one way and cannot form a cycle.
# - A layer's headers are reachable only as "<name>/header.hpp" through an include root of its
#   own, ${CMAKE_BINARY_DIR}/layers/<name>, holding one link to engine/<name>.
# - A layer's code sees its own root and the roots of the layers it names, and no other: not
#   those of a layer above it, nor those of a layer it reaches only through another. Linking is
#   transitive; visibility is not. So an include of a layer it does not name fails to compile,
#   even one that its named layers' headers make (name that layer too). tests/architecture
#   checks that it does. Code outside the engine that is not a tool (tests) sees every root its
#   links reach; a tool names its layers with crystals_use_layers.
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
  crystals_see_layers(crystals_${name} ${name} ${ARG_LAYERS})
  # Seen by what is not engine code itself: this layer's root and those of all it reaches.
  set(reach ${name})
  foreach(lower IN LISTS ARG_LAYERS)
    get_property(lower_reach GLOBAL PROPERTY CRYSTALS_LAYER_REACH_${lower})
    list(APPEND reach ${lower_reach})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  set_property(GLOBAL PROPERTY CRYSTALS_LAYER_REACH_${name} ${reach})
  set(outside "$<NOT:$<BOOL:$<TARGET_PROPERTY:CRYSTALS_LAYER>>>")
  foreach(layer IN LISTS reach)
    target_include_directories(crystals_${name} INTERFACE
                               "$<${outside}:${CMAKE_BINARY_DIR}/layers/${layer}>")
  endforeach()
  list(TRANSFORM ARG_LAYERS PREPEND crystals_ OUTPUT_VARIABLE lower_targets)
  target_link_libraries(crystals_${name} PUBLIC crystals_options ${lower_targets} ${ARG_PUBLIC_LIBS}
                                         PRIVATE ${ARG_PRIVATE_LIBS})
  set_property(GLOBAL APPEND PROPERTY CRYSTALS_LAYERS_ADDED ${name})
  # What it names, for the layer probes (tests/architecture) and the check of the architecture
  # document against the build.
  set_property(GLOBAL PROPERTY CRYSTALS_LAYER_NAMES_${name} ${ARG_LAYERS})
endfunction()

# crystals_see_layers(<target> <layers...>): <target> is compiled as engine code: it sees the
# include roots of exactly the layers named (and those its own include directories add).
function(crystals_see_layers target)
  set_property(TARGET ${target} PROPERTY CRYSTALS_LAYER ON)
  foreach(layer IN LISTS ARGN)
    target_include_directories(${target} PRIVATE ${CMAKE_BINARY_DIR}/layers/${layer})
  endforeach()
endfunction()

# crystals_use_layers(<tool> LAYERS <layers...>): a tool links the layers it names and sees
# their headers only, as a layer does. (The tools are added before the engine: a name that is
# not a layer fails when the build is generated.)
function(crystals_use_layers target)
  cmake_parse_arguments(ARG "" "" "LAYERS" ${ARGN})
  foreach(layer IN LISTS ARG_LAYERS)
    target_link_libraries(${target} PRIVATE crystals_${layer})
  endforeach()
  crystals_see_layers(${target} ${ARG_LAYERS})
endfunction()
