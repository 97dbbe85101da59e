#pragma once

#include <filesystem>
#include <string>

namespace augmap::test {

// Path of a file under ../shared/data (or $AUGMAP_SHARED_DATA), empty if it does not exist.
inline std::string sharedData(const std::string& relative) {
    const char* env = std::getenv("AUGMAP_SHARED_DATA");
    const std::filesystem::path base = env && *env ? env : AUGMAP_SHARED_DATA;
    const std::filesystem::path p = base / relative;
    std::error_code ec;
    return std::filesystem::exists(p, ec) ? p.string() : std::string();
}

// Path inside the source tree (resources, scenarios).
inline std::string sourcePath(const std::string& relative) {
    return (std::filesystem::path(AUGMAP_SOURCE_DIR) / relative).string();
}

}  // namespace augmap::test

// Skips the current Qt test when the shared file is absent; defines `var` as its path.
#define AUGMAP_REQUIRE_SHARED(var, relative)                      \
    const std::string var = ::augmap::test::sharedData(relative); \
    if (var.empty()) QSKIP("../shared/data/" relative " not present; skipping")
