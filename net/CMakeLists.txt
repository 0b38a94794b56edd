# FIRASim / VSSReferee protocol: our own .proto files (from the published field
# lists), codecs, Asio UDP, the server and the client.
set(SB_PROTO_NAMES common packet vssref_common vssref_command vssref_placement)
list(TRANSFORM SB_PROTO_NAMES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/proto/ OUTPUT_VARIABLE SB_PROTO_FILES)
list(TRANSFORM SB_PROTO_FILES APPEND .proto)
# The tests generate Python modules from the same files.
set(SB_PROTO_NAMES_FOR_TESTS ${SB_PROTO_NAMES} PARENT_SCOPE)
set(SB_PROTO_FILES_FOR_TESTS ${SB_PROTO_FILES} PARENT_SCOPE)
set(SB_PROTO_OUT ${PROJECT_BINARY_DIR}/net/proto)
file(MAKE_DIRECTORY ${SB_PROTO_OUT})

add_library(sb_net_proto STATIC ${SB_PROTO_FILES})
protobuf_generate(TARGET sb_net_proto LANGUAGE cpp APPEND_PATH
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/proto PROTOC_OUT_DIR ${SB_PROTO_OUT})
# Generated code: not ours to warn about. SYSTEM keeps its headers quiet in ours.
target_compile_options(sb_net_proto PRIVATE -w)
target_include_directories(sb_net_proto SYSTEM PUBLIC ${PROJECT_BINARY_DIR} ${SB_PROTO_OUT})
target_link_libraries(sb_net_proto PUBLIC protobuf::libprotobuf)

add_library(sb_net
  client.cc
  codec.cc
  server.cc
  udp.cc
)
add_library(sb::net ALIAS sb_net)
target_link_libraries(sb_net PUBLIC sb::match PRIVATE sb_net_proto Threads::Threads)
target_include_directories(sb_net SYSTEM PRIVATE ${ASIO_INCLUDE_DIR})
target_compile_definitions(sb_net PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
