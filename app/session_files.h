#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/session.h"
#include "pipeline/source_spec.h"

namespace augmap {

// Session files: an engine Session plus what the app keeps in its settings block (the source
// it maps, the sensor time it ended at, the operator's view settings), written and read in one
// place.
struct SessionFile {
    Session session;
    SourceSpec spec;               // what to map on with, resume state set to the saved map
    double stamp = 0.0;            // sensor time the session ended at
    nlohmann::json view_settings;  // speed, auto_sync, view_mode (an object; may be empty)
};

// Writes `file` atomically. Throws IoError naming the file.
void writeSessionFile(const std::filesystem::path& file, Session session, const SourceSpec& spec,
                      double stamp, const nlohmann::json& view_settings);
// Reads `file`; `base` gives what the file does not (scenario folders). Throws IoError naming
// the file; nothing is half-read.
SessionFile readSessionFile(const std::filesystem::path& file, const SourceSpec& base);

}  // namespace augmap
