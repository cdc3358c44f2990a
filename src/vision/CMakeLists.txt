# The SSL-Vision messages are built here, the first module that needs them (the .proto files are
# in proto/).
include(${CMAKE_SOURCE_DIR}/proto/CMakeLists.txt)
# OpenCV's image and video I/O (imgcodecs, videoio) are not linked: they come in through
# libplaymaker_media.so, loaded on first use (playmaker/vision/media.h).
playmaker_module(vision DEPS playmaker_core playmaker_ssl_proto opencv_core opencv_imgproc
                 opencv_calib3d protobuf::libprotobuf ${CMAKE_DL_LIBS})

add_library(playmaker_media MODULE media_module/media_module.cpp)
playmaker_strict(playmaker_media)
target_include_directories(playmaker_media PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(playmaker_media PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
set_target_properties(playmaker_media PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PLAYMAKER_BIN_DIR}
                                                 CXX_VISIBILITY_PRESET hidden)
# Built with whatever uses the module, and found by tests wherever their executables are.
add_dependencies(playmaker_vision playmaker_media)
target_compile_definitions(playmaker_vision
                           PRIVATE PLAYMAKER_MEDIA_BUILD_PATH="$<TARGET_FILE:playmaker_media>")
# Installed where media.cpp looks from an installed executable (bin/../lib/playmaker).
install(TARGETS playmaker_media LIBRARY DESTINATION lib/playmaker)
