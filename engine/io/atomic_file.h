#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "io/io_error.h"

namespace augmap {

// One file of a set written by writeFilesAtomic(); `bytes` must outlive the call.
struct PendingFile {
    std::filesystem::path path;
    std::string_view bytes;
};

// Replaces (or creates) `path` with `bytes` atomically: a temporary file in the same folder is
// written, fsync'd and renamed over the target, then the folder is fsync'd. On any failure the
// temporary file is removed, the target is left as it was, and IoError names the path and the
// errno text. An existing target keeps its permission bits; a new one gets 0666 & ~umask.
// Temporaries of the same target left by a killed writer (hidden ".<name>.tmp-*", older than a
// minute, not locked by a live writer) are removed first.
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

// Writes a set of files (e.g. a map's YAML and its image) so that a failure leaves none of them
// new: all temporaries are written and fsync'd first, existing targets are backed up by hard
// link, and if one of the renames fails the ones already done are rolled back. The files are
// renamed in the given order (put the file that refers to the others last). Only a crash in the
// middle of the renames can leave some files replaced and others not. Throws IoError, or
// std::invalid_argument if a path appears twice.
void writeFilesAtomic(std::span<const PendingFile> files);

// The whole content of a regular file. Throws IoError if it cannot be opened or read, is a
// directory or anything else that is not a regular file (a FIFO, /dev/zero), or is larger than
// max_bytes.
std::string readFileBytes(const std::filesystem::path& path,
                          std::size_t max_bytes = std::size_t{1} << 32);

}  // namespace augmap
