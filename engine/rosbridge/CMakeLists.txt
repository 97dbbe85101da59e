# engine/rosbridge: ROS messages in rosbridge's JSON / CBOR encodings, and what a client needs to
# turn a robot's topics into readings (a planar tf buffer, the stream assembler). No Qt.
target_sources(augmap_engine_rosbridge PRIVATE
    ros_messages.h ros_messages.cpp
    tf_buffer.h tf_buffer.cpp
    stream_assembler.h stream_assembler.cpp
    rosbridge_frame.h rosbridge_frame.cpp)
