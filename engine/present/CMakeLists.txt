# Presentation, every way a frame reaches the screen: the swapchain (present_frames), X11 images
# without a swapchain for CPU devices (x11_*), a Wayland surface's frame callbacks
# (wayland_frames), and the choice between them for one window (presentation_choice,
# window_output).
# GLFW's native X11 and Wayland accessors are looked up at run time (x11_image_present.cpp,
# wayland_frames.cpp), so that a GLFW built for either platform alone still starts.
# wayland-client (libwayland-dev): the frame callbacks of the window's Wayland surface.
# Xext (libxext-dev): MIT-SHM, the X11 images' shared memory (x11_shm_images.cpp).
crystals_add_layer(present
  SOURCES present_frames.cpp presentation_choice.cpp window_output.cpp wayland_frames.cpp
          x11_image_present.cpp x11_pixels.cpp x11_shm_images.cpp x11_handles.cpp x11_frames.cpp
  LAYERS core vk scene glsl io compare render window cli
  PRIVATE_LIBS glfw X11::X11 X11::Xext PkgConfig::WAYLAND_CLIENT)
