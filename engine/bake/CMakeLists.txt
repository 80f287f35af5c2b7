# The baker: one GL 3.3 program read (checked regular files), compiled and named as the engine's
# programs are. The one implementation of glslbake (the build's programs) and resgen bake (a
# user's effect); each tool writes its three files its own way.
crystals_add_layer(bake SOURCES baked_program.cpp LAYERS core files res glsl)
