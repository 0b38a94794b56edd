# The build fingerprint records carry (io/build_info.h). sb_build_info(target) gives the
# target a generated build_info_gen.h: the compiler, flags, OSMesa and Box2D versions
# from the configure, and the git commit and dirty flag, read again at every build. Run as a
# script (-P), this file writes that header; configure_file touches it only when its
# text changed, so a build at the same commit recompiles nothing.

if(CMAKE_SCRIPT_MODE_FILE)
  include(${SB_VARS})
  set(SB_BUILD_COMMIT unknown)
  set(SB_BUILD_DIRTY -1)  # unknown
  if(SB_GIT)
    # Only the source folder's own checkout: not a repository it was unpacked inside.
    execute_process(COMMAND ${SB_GIT} -C ${SB_SOURCE_DIR} rev-parse --show-toplevel HEAD
                    OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_QUIET
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(REPLACE "\n" ";" out "${out}")
    list(LENGTH out n)
    if(rc EQUAL 0 AND n EQUAL 2)
      list(GET out 0 top)
      list(GET out 1 head)
      file(REAL_PATH "${top}" top)
      file(REAL_PATH "${SB_SOURCE_DIR}" src)
      if(top STREQUAL src AND head MATCHES "^[0-9a-f]+$")
        set(SB_BUILD_COMMIT ${head})
        # Tracked files only: a stray untracked file is not part of the build.
        execute_process(COMMAND ${SB_GIT} -C ${SB_SOURCE_DIR} status --porcelain
                                --untracked-files=no
                        OUTPUT_VARIABLE status RESULT_VARIABLE rc ERROR_QUIET)
        if(rc EQUAL 0)
          if(status STREQUAL "")
            set(SB_BUILD_DIRTY 0)
          else()
            set(SB_BUILD_DIRTY 1)
          endif()
        endif()
      endif()
    endif()
  endif()
  configure_file(${SB_TEMPLATE} ${SB_OUT} @ONLY)
  return()
endif()

function(sb_build_info target)
  # The flags every source gets: the build type's, the project's options and definitions.
  # Warning options are left out: they change no code, so ci and release builds match.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" type)
  separate_arguments(given UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${type}}")
  if(CMAKE_CXX_EXTENSIONS)
    list(APPEND given -std=gnu++${CMAKE_CXX_STANDARD})
  else()
    list(APPEND given -std=c++${CMAKE_CXX_STANDARD})
  endif()
  get_directory_property(options COMPILE_OPTIONS)
  get_directory_property(definitions COMPILE_DEFINITIONS)
  list(APPEND given ${options})
  foreach(d IN LISTS definitions)
    list(APPEND given -D${d})
  endforeach()
  set(flags "")
  foreach(f IN LISTS given)
    if(f MATCHES "^-W" AND NOT f MATCHES "^-W[alp],")
      continue()
    endif()
    list(APPEND flags ${f})
  endforeach()
  list(JOIN flags " " flags)
  string(REPLACE "\\" "\\\\" flags "${flags}")
  string(REPLACE "\"" "\\\"" flags "${flags}")
  set(osmesa "")
  if(SB_WITH_OSMESA)
    set(osmesa "${OSMESA_VERSION}")
  endif()
  find_package(Git QUIET)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/build_info)
  file(WRITE ${dir}/vars.cmake.in
       "set(SB_BUILD_COMPILER \"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\")\n"
       "set(SB_BUILD_FLAGS [==[${flags}]==])\n"
       "set(SB_BUILD_OSMESA \"${osmesa}\")\n"
       # Box2D 2.4.1's own b2_version still says 2.4.0: its package's version instead.
       "set(SB_BUILD_BOX2D \"${box2d_VERSION}\")\n")
  configure_file(${dir}/vars.cmake.in ${dir}/vars.cmake COPYONLY)
  add_custom_target(${target}_build_info
    COMMAND ${CMAKE_COMMAND} -DSB_VARS=${dir}/vars.cmake -DSB_GIT=${GIT_EXECUTABLE}
            -DSB_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DSB_TEMPLATE=${PROJECT_SOURCE_DIR}/cmake/build_info.h.in
            -DSB_OUT=${dir}/build_info_gen.h -P ${CMAKE_CURRENT_FUNCTION_LIST_FILE}
    BYPRODUCTS ${dir}/build_info_gen.h
    COMMENT "" VERBATIM)
  add_dependencies(${target} ${target}_build_info)
  target_include_directories(${target} PRIVATE ${dir})
endfunction()
