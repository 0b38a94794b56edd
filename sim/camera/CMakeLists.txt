# Placeholder until the module lands: the owning change replaces this file.
add_library(sb_camera INTERFACE)
add_library(sb::camera ALIAS sb_camera)
target_link_libraries(sb_camera INTERFACE sb::common)
