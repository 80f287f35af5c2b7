# What the tests under the sanitizers need (docs/sanitizers.md): the suppressions (lsan.supp)
# and a preload that keeps the driver and the layers mapped until LeakSanitizer reports.
if(CRYSTALS_SANITIZE OR CRYSTALS_FUZZ)
  # Not instrumented (no crystals_options): it replaces one libc function, nothing else.
  add_library(crystals_keep_loaded SHARED keep_loaded.c)
  target_compile_options(crystals_keep_loaded PRIVATE -Wall -Wextra -Werror)
  set_target_properties(crystals_keep_loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                                        ${CRYSTALS_KEEP_LOADED_DIR})
  add_dependencies(asan_tests crystals_keep_loaded)
endif()
