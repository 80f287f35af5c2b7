# GLFW's native X11 accessors are looked up at run time (x11_image_present.cpp), so that a
# Wayland-only GLFW still starts.
crystals_add_layer(window
  SOURCES window.cpp input.cpp x11_image_present.cpp x11_frames.cpp
  LAYERS core vk scene io render
  PRIVATE_LIBS glfw X11::X11)
