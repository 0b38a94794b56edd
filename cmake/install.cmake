# cmake --install BUILD --prefix P: P/bin/soccerbench, its helpers in
# P/libexec/soccerbench/ and its data in P/share/soccerbench/ (the layout set in the
# top-level CMakeLists.txt, which common/locations.cc finds relative to the binary).
# Tests, benchmarks and fuzzers are not installed. The fuzzy rule base is compiled in
# (controller/fuzzy_shoot_fll.h.in), so no .fll ships.
install(TARGETS soccerbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS soccerbench_codec LIBRARY DESTINATION ${SB_INSTALL_HELPERDIR})
if(SB_WITH_OSMESA)
  install(TARGETS soccerbench_scene RUNTIME DESTINATION ${SB_INSTALL_HELPERDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config ${PROJECT_SOURCE_DIR}/scenarios
        DESTINATION ${SB_INSTALL_DATADIR})

# cpack -G DEB (in the build folder): a package for /usr. Its Depends are Debian 12's
# runtime packages of the libraries the three files link (readelf NEEDED, dpkg -S),
# with the versions dpkg-shlibdeps gives; named here so packaging needs no dpkg-dev.
set(CPACK_PACKAGE_NAME soccerbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR soccerbench)
set(CPACK_PACKAGE_CONTACT "soccerbench maintainers <soccerbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "reproducible robot-soccer test bench (MiroSot/VSSS 3v3: simulator, camera, vision, controllers)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(SB_DEB_DEPENDS
  "libc6 (>= 2.35)" "libgcc-s1 (>= 3.0)" "libstdc++6 (>= 11)"
  "libbox2d2 (>= 2.4.1)" "libfuzzylite6.0 (>= 6.0+dfsg)" "libnlopt0 (>= 2.6.1)"
  "libprotobuf32 (>= 3.21.12)" "libyaml-cpp0.7 (>= 0.7.0)"
  "libopencv-core406 (>= 4.6.0+dfsg)" "libopencv-imgproc406 (>= 4.6.0+dfsg)"
  "libopencv-calib3d406 (>= 4.6.0+dfsg)" "libopencv-imgcodecs406 (>= 4.6.0+dfsg)"
  "libopencv-videoio406 (>= 4.6.0+dfsg)")
if(SB_WITH_OSMESA)
  list(APPEND SB_DEB_DEPENDS "libosmesa6 (>= 10.2~)")
endif()
list(JOIN SB_DEB_DEPENDS ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
include(CPack)
