# The FIRASim / VSSReferee protocol: codecs, serve over loopback with a C++
# client, a second implementation in Python, and serve against client.
sb_add_test(net_codec_test SOURCES codec_test.cc LIBS sb::net sb_net_proto LABELS net)
sb_add_test(net_server_test SOURCES server_test.cc LIBS sb::net sb_net_proto LABELS net)

# The Python client needs Debian's python3-protobuf; the protocol's Python
# modules are generated here from our .proto files.
find_program(SB_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SB_SYSTEM_PYTHON)
  set(SB_PY_OUT ${CMAKE_CURRENT_BINARY_DIR}/py)
  file(MAKE_DIRECTORY ${SB_PY_OUT})
  set(SB_PY_MODULES)
  foreach(name ${SB_PROTO_NAMES_FOR_TESTS})
    list(APPEND SB_PY_MODULES ${SB_PY_OUT}/${name}_pb2.py)
  endforeach()
  add_custom_command(OUTPUT ${SB_PY_MODULES}
    COMMAND protobuf::protoc --python_out=${SB_PY_OUT} -I ${PROJECT_SOURCE_DIR}/net/proto
            ${SB_PROTO_FILES_FOR_TESTS}
    DEPENDS ${SB_PROTO_FILES_FOR_TESTS}
    COMMENT "Python modules of the protocol")
  add_custom_target(net_python_protos ALL DEPENDS ${SB_PY_MODULES})
  add_test(NAME net.python_client
           COMMAND ${SB_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
                   $<TARGET_FILE:soccerbench> ${SB_PY_OUT})
  set_tests_properties(net.python_client PROPERTIES LABELS net TIMEOUT 120)
endif()

if(SB_WITH_OSMESA)
  set(SB_FEED vision)
else()
  set(SB_FEED truth)
endif()
add_test(NAME net.serve_v_client
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_client_test.sh $<TARGET_FILE:soccerbench> ${SB_FEED})
set_tests_properties(net.serve_v_client PROPERTIES LABELS net TIMEOUT 300)

# First contact, no team software: the waiting lines, --wait-s, Ctrl-C, "external".
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME net.serve_first_contact
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/serve_first_contact_test.py
                 $<TARGET_FILE:soccerbench> ${SB_FEED})
set_tests_properties(net.serve_first_contact PROPERTIES LABELS net TIMEOUT 120)

# Two suites at once: every net test against its twin, side by side (port_offset.*).
if(SB_SYSTEM_PYTHON)
  set(SB_CONCURRENT_PY ${SB_SYSTEM_PYTHON} ${SB_PY_OUT})
endif()
add_test(NAME net.concurrent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/concurrent_test.sh $<TARGET_FILE:soccerbench>
                 $<TARGET_FILE:net_server_test> ${SB_FEED} ${SB_CONCURRENT_PY})
set_tests_properties(net.concurrent PROPERTIES LABELS net TIMEOUT 300)
