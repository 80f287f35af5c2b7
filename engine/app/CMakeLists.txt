crystals_add_layer(app
  SOURCES options.cpp simulation.cpp headless.cpp window_app.cpp
  LAYERS core vk scene io assets render window
  PRIVATE_LIBS glfw)

add_executable(crystals main.cpp)
target_link_libraries(crystals PRIVATE crystals_app)
target_compile_definitions(crystals PRIVATE CRYSTALS_VERSION="${PROJECT_VERSION}")
# The program lands in build/PRESET/engine/, where the scripts and tests look for it.
set_target_properties(crystals PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/engine)
