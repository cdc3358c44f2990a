playmaker_module(core DEPS Eigen3::Eigen fmt::fmt Threads::Threads)
# yaml-cpp is private: only config.cpp sees it (config.h wraps its nodes), so no other target
# can come to depend on it through core's headers.
target_link_libraries(playmaker_core PRIVATE yaml-cpp)
