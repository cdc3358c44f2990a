# The SSL-Vision messages are built here, the first module that needs them (the .proto files are
# in proto/).
include(${CMAKE_SOURCE_DIR}/proto/CMakeLists.txt)
playmaker_module(vision DEPS playmaker_core playmaker_ssl_proto ${OpenCV_LIBS} protobuf::libprotobuf)
