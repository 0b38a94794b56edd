# One folder per module, each owning its own CMakeLists.txt.
# sb_add_test(<name> SOURCES ... LIBS ...): a GoogleTest binary whose tests
# are registered one by one with ctest.
function(sb_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

sb_add_module_subdirs(common sim camera vision predict controller match codec io bench report net tools
                      fuzz)
# The installed program (cmake --install into a temporary prefix).
add_subdirectory(install)

# The tree follows .clang-format.
find_program(SB_CLANG_FORMAT clang-format)
if(SB_CLANG_FORMAT)
  add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh)
endif()
