# GLFW's native X11 and Wayland accessors are looked up at run time (x11_image_present.cpp,
# wayland_frames.cpp), so that a GLFW built for either platform alone still starts.
# wayland-client (libwayland-dev): the frame callbacks of the window's Wayland surface.
# Xext (libxext-dev): MIT-SHM, the X11 images' shared memory (x11_shm_images.cpp).
crystals_add_layer(window
  SOURCES window.cpp input.cpp x11_image_present.cpp x11_pixels.cpp
          x11_shm_images.cpp x11_handles.cpp x11_frames.cpp wayland_frames.cpp
  LAYERS core vk scene io render
  PRIVATE_LIBS glfw X11::X11 X11::Xext PkgConfig::WAYLAND_CLIENT)
