# Placeholder until the module lands: the owning change replaces this file.
add_library(sb_predict INTERFACE)
add_library(sb::predict ALIAS sb_predict)
target_link_libraries(sb_predict INTERFACE sb::common)
