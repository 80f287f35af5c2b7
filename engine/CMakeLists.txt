# The engine, one static library per layer, added bottom-up: a layer may use only the layers
# added before it, and sees only their headers (cmake/EngineLayers.cmake). docs/architecture.md
# draws the graph.
# (crystals_add_layer: cmake/EngineLayers.cmake, included by the top-level CMakeLists.txt)

add_subdirectory(core)    # errors and the log
add_subdirectory(files)   # POSIX files: checked reads, descriptor names, the one output policy
add_subdirectory(res)     # the RES archive format
add_subdirectory(glsl)    # GL 3.3 GLSL to SPIR-V (glslang), reflection
add_subdirectory(bake)    # one GL program read, compiled and named: glslbake's and resgen bake's
add_subdirectory(vk)      # one Vulkan concern per file
add_subdirectory(scene)   # the scene as data: crystals, animations, camera, OBJ meshes
add_subdirectory(io)      # PNG files, image decoding, watched files
add_subdirectory(compare) # pictures judged: the golden tolerance, heat maps, reports
add_subdirectory(assets)  # where resources come from: the embedded archive, --assets
add_subdirectory(render)  # the frame: render passes, programs, the post chain, readback
add_subdirectory(window)  # the desktop window: GLFW, full screen, its surface
add_subdirectory(cli)     # the command line: options, values, rules, --script, --out
add_subdirectory(present) # a frame to the screen: swapchain, X11 images, Wayland frame callbacks
add_subdirectory(app)     # the program `crystals`: shared/, headless/, window/, input/, overlay/, checks/

# The layers and what each names, one line each, for tests/architecture's check of
# docs/architecture.md against the build.
get_property(layers GLOBAL PROPERTY CRYSTALS_LAYERS_ADDED)
set(layer_lines "")
foreach(layer IN LISTS layers)
  get_property(names GLOBAL PROPERTY CRYSTALS_LAYER_NAMES_${layer})
  list(JOIN names " " names)
  string(APPEND layer_lines "${layer}: ${names}\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/layers/links.txt CONTENT "${layer_lines}")
