# Placeholder until the module lands: the owning change replaces this file.
add_library(sb_controller INTERFACE)
add_library(sb::controller ALIAS sb_controller)
target_link_libraries(sb_controller INTERFACE sb::common)
