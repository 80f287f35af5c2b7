# Installation and the Debian package (issue 23, item 4): `cmake --install BUILD --prefix P`
# puts crystals, resgen and resread in P/bin, their man pages in P/share/man/man1 and the
# documentation in P/share/doc/crystals; the programs need nothing else (the assets are
# embedded, the Vulkan loader is opened at run time). `scripts/package` runs CPack for a .deb.
include(GNUInstallDirs)

install(TARGETS crystals resgen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# resread is resgen invoked under that name (the 2014 extract mode).
install(CODE "file(CREATE_LINK resgen \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/resread\" SYMBOLIC)")

# Man pages from the programs' own --help (Debian's help2man), with the sections --help does
# not hold (exit statuses, files, examples) from docs/man/NAME.h2m.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_dir ${CMAKE_BINARY_DIR}/man)
  set(man_pages)
  foreach(page crystals resgen)
    set(include ${PROJECT_SOURCE_DIR}/docs/man/${page}.h2m)
    add_custom_command(
      OUTPUT ${man_dir}/${page}.1
      COMMAND ${CMAKE_COMMAND} -E make_directory ${man_dir}
      COMMAND ${HELP2MAN} --no-info --no-discard-stderr --include ${include}
              --version-string=${PROJECT_VERSION} --output ${man_dir}/${page}.1 $<TARGET_FILE:${page}>
      DEPENDS ${page} ${include}
      COMMENT "Man page ${page}.1 from ${page} --help"
      VERBATIM)
    list(APPEND man_pages ${man_dir}/${page}.1)
  endforeach()
  # resread's page is resgen's (the same program).
  add_custom_command(
    OUTPUT ${man_dir}/resread.1
    COMMAND ${CMAKE_COMMAND} -E echo ".so man1/resgen.1" > ${man_dir}/resread.1
    COMMENT "Man page resread.1"
    VERBATIM)
  list(APPEND man_pages ${man_dir}/resread.1)
  add_custom_target(crystals_man_pages ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no man pages (Debian package help2man)")
endif()

install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} PATTERN man EXCLUDE)

# The Debian package. Its Depends come from dpkg-shlibdeps (the libraries the programs link),
# plus what no ELF header names: the Vulkan loader, opened at run time by volk. A device is
# recommended (lavapipe, for nodes without a GPU); ffmpeg only for video outputs.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME crystals)
set(CPACK_PACKAGE_CONTACT "crystals developers <crystals@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Vulkan scene demo and headless renderer (Demo Math)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libvulkan1")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "mesa-vulkan-drivers")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg")
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
include(CPack)
