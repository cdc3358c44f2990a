# nlohmann_json is header-only (Debian's nlohmann-json3-dev); the frame log writes and reads with it.
find_package(nlohmann_json 3.9 REQUIRED)
# zlib (Debian's zlib1g-dev) writes and reads the SSL log files, plain or gzip (.log.gz).
find_package(ZLIB REQUIRED)
playmaker_module(io DEPS playmaker_vision playmaker_core playmaker_ssl_proto nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads)
