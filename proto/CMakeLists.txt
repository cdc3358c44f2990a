# playmaker_ssl_proto: the SSL-Vision messages (our own .proto files, ssl-protocols.md §1).
# Included from src/vision/CMakeLists.txt (vision decodes them; io and tests encode them).
# Generated headers: #include "ssl_vision_wrapper.pb.h".
file(GLOB protos CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.proto)
add_library(playmaker_ssl_proto STATIC ${protos})
set(proto_out ${CMAKE_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${proto_out})
protobuf_generate(TARGET playmaker_ssl_proto LANGUAGE cpp APPEND_PATH
  IMPORT_DIRS ${CMAKE_CURRENT_LIST_DIR}
  PROTOC_OUT_DIR ${proto_out})
target_include_directories(playmaker_ssl_proto PUBLIC ${proto_out})
target_link_libraries(playmaker_ssl_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to warn about.
target_compile_options(playmaker_ssl_proto PRIVATE -w)
