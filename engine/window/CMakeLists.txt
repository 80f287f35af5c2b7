# The desktop window: GLFW, full screen, its Vulkan surface. What is drawn into it is
# presented by engine/present; its input is read by engine/app/input.
crystals_add_layer(window
  SOURCES window.cpp
  LAYERS core vk
  PRIVATE_LIBS glfw)
