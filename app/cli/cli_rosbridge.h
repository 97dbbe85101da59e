#pragma once

// The rosbridge link of augmap-cli, shared by `run` and `ros`: serving (--rosbridge-listen) and
// connecting to a robot's rosbridge server (--rosbridge). Only built with Qt
// (AUGMAP_WITH_ROSBRIDGE).

#include <memory>
#include <string>
#include <vector>

#include "cli_args.h"
#include "rosbridge/rosbridge_client.h"
#include "rosbridge/rosbridge_server.h"
#include "rosbridge/rosbridge_source.h"

namespace augmap::cli {

// Value options of the server: --rosbridge-listen [ADDRESS:]PORT, --rosbridge-wait N (map only
// once N clients subscribe to /scan: a log replayed to another mapper).
std::vector<std::string> rosbridgeServerOptions();
// Value options of the client: --rosbridge URL, topic and frame names, --rosbridge-style.
std::vector<std::string> rosbridgeClientOptions();

// Starts the server --rosbridge-listen asks for (null without the option) and says on stderr
// where it listens ("rosbridge: serving ws://127.0.0.1:9090"). relay_stream: the source is a
// simulator or a log, whose stream the server relays. Throws UsageError for a bad address,
// RunFailure when it cannot listen.
std::shared_ptr<RosbridgeServer> startRosbridgeServer(const Args& args, bool relay_stream);

// The client options from --rosbridge and its companions. Throws UsageError.
RosbridgeClientOptions rosbridgeClientOptionsFrom(const Args& args);

}  // namespace augmap::cli
