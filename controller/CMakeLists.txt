# sb::controller: motion controllers (proportional, fuzzy via fuzzylite), shooting skill,
# goalkeeper and team strategy. Depends on sb::common and fuzzylite only.

# Embed the shipped rule base at build time so an installed binary needs no source tree;
# re-run the configure step whenever the .fll changes.
set(SB_FLL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/fuzzy_shoot.fll)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SB_FLL_FILE})
file(READ ${SB_FLL_FILE} SB_FLL_CONTENT)
set(SB_FLL_HEADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/fuzzy_shoot_fll.h.in
               ${SB_FLL_HEADER_DIR}/controller/fuzzy_shoot_fll.h @ONLY)

add_library(sb_controller
  arrival.cc
  fuzzy.cc
  fuzzy_shape.cc
  motion.cc
  proportional.cc
  strategy.cc
  subcontrollers.cc
)
add_library(sb::controller ALIAS sb_controller)
target_include_directories(sb_controller PRIVATE ${SB_FLL_HEADER_DIR})
target_compile_definitions(sb_controller PRIVATE SB_CONTROLLER_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sb_controller PUBLIC sb::common PRIVATE PkgConfig::FUZZYLITE)
