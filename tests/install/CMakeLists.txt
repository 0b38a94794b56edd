# cmake --install into a temporary prefix, then the installed program from an empty
# folder: helpers and data found relative to it, never in the source or build tree.
add_test(NAME install.prefix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} $<BOOL:${SB_WITH_OSMESA}>)
set_tests_properties(install.prefix PROPERTIES LABELS install TIMEOUT 120)
