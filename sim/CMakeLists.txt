# Placeholder until the module lands: the owning change replaces this file.
add_library(sb_sim INTERFACE)
add_library(sb::sim ALIAS sb_sim)
target_link_libraries(sb_sim INTERFACE sb::common)
