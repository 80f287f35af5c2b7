# The installed programs and the Debian package (cmake/Packaging.cmake): install_test.sh
# installs the build into a temporary prefix and runs the programs from there, and makes the
# .deb with CPack into its temporary folder and reads its control fields and contents.
if(HELP2MAN)
  add_test(NAME package_install_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(package_install_test PROPERTIES LABELS package TIMEOUT 300)
endif()
