# placeholder: filled in by the shaders work
