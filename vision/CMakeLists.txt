# Placeholder until the module lands: the owning change replaces this file.
add_library(sb_vision INTERFACE)
add_library(sb::vision ALIAS sb_vision)
target_link_libraries(sb_vision INTERFACE sb::common)
