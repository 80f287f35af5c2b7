# Tests of the glslbake tool: its outputs and exit codes, and the programs the build baked (the
# files the engine embeds). Their support is tests/glsl's.
crystals_add_gtest(glslbake_cli_test SOURCES cli_test.cpp LIBS glsl_test_support)
target_compile_definitions(glslbake_cli_test PRIVATE GLSLBAKE_EXECUTABLE="$<TARGET_FILE:glslbake>")
add_dependencies(glslbake_cli_test glslbake)

string(REPLACE ";" "," program_files "${CRYSTALS_PROGRAM_FILES}")
target_compile_definitions(glslbake_cli_test PRIVATE CRYSTALS_ARCHIVE_DIR="${CMAKE_BINARY_DIR}/archive"
                                                 CRYSTALS_PROGRAM_FILES="${program_files}")
add_dependencies(glslbake_cli_test crystals_programs)

# The two bakers, glslbake and resgen bake, against one rule for a program's name.
crystals_add_gtest(glslbake_name_rule_test SOURCES name_rule_test.cpp LIBS glsl_test_support)
target_compile_definitions(glslbake_name_rule_test PRIVATE
                           GLSLBAKE_EXECUTABLE="$<TARGET_FILE:glslbake>"
                           RESGEN_EXECUTABLE="$<TARGET_FILE:resgen>")
add_dependencies(glslbake_name_rule_test glslbake resgen)
