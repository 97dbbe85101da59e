# augmap_rosbridge: the rosbridge v2 protocol over Qt WebSockets, as a server (maps out, edits
# in, the stream relayed) and as a client of a robot's rosbridge server (a live source). Narrow
# interface: plain C++ types (MapLink, LiveSource), no Qt in its headers; the message encoding
# is engine/rosbridge.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui WebSockets)
add_library(augmap_rosbridge STATIC
    rosbridge_server.h rosbridge_server.cpp
    rosbridge_client.h rosbridge_client.cpp
    rosbridge_source.h rosbridge_source.cpp
    png_compression.h png_compression.cpp)
target_compile_features(augmap_rosbridge PUBLIC cxx_std_20)
target_include_directories(augmap_rosbridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(augmap_rosbridge
    PUBLIC augmap_engine
    PRIVATE Qt6::Core Qt6::Gui Qt6::WebSockets augmap_warnings)
