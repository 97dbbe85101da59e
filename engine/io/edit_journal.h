#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/io_error.h"
#include "merge/edit_layer.h"

namespace augmap {

// One acknowledged batch of edit changes.
struct JournalRecord {
    std::uint64_t seq = 0;     // increasing across the journal's life (rotation included)
    double sensor_time = 0.0;  // the sensor clock when the operator made the change
    std::vector<EditChange> changes;
};

// A line of the journal that could not be used.
struct JournalProblem {
    int line = 0;  // 1-based
    std::string message;
};

// What a journal file holds.
struct JournalReplay {
    double resolution = 0.0;              // of the edit layer the changes belong to
    std::vector<JournalRecord> records;   // the valid records, in order
    std::vector<JournalProblem> corrupt;  // complete lines that failed their checksum or checks
    bool torn_tail = false;         // the last record was cut off (a crash mid-write); left out
    std::uint64_t next_seq = 1;     // the sequence number the next append gets
    std::uint64_t valid_bytes = 0;  // file length up to the end of the last complete line
    // Applies every record, in order, to `layer` (its resolution must match).
    void applyTo(EditLayer& layer) const;
};

// An append-only crash journal of edit changes. Each line is "<crc32 hex> <json>\n"; line 1 is
// a header {"augmap_edit_journal": 1, "resolution": r, "first_seq": n}, every further line a
// record {"seq", "t", "c": [[x, y, value], ...]}. append() returns only after fsync, so an
// acknowledged change survives a crash. Not thread-safe: use from one thread.
class EditJournal {
public:
    // Opens the journal at `path`, creating it (with its header) if absent. An existing journal
    // is replayed (see recovered()); a torn last record is cut off so that appends start on a
    // clean line. Throws IoError if the file cannot be created or read, is not a journal, or
    // records a different resolution.
    EditJournal(const std::filesystem::path& path, double resolution);
    EditJournal(EditJournal&& other) noexcept;
    EditJournal& operator=(EditJournal&& other) noexcept;
    EditJournal(const EditJournal&) = delete;
    EditJournal& operator=(const EditJournal&) = delete;
    ~EditJournal();

    // What the file held when it was opened.
    const JournalReplay& recovered() const { return m_recovered; }
    const std::filesystem::path& path() const { return m_path; }
    // The sequence number the next append() will use.
    std::uint64_t nextSeq() const { return m_next_seq; }

    // Appends one record and fsyncs it; returns its sequence number. Throws std::invalid_argument
    // for an edit value other than 0 / 100 / -100 or a non-finite time, IoError if the write or
    // the fsync fails (the file is then cut back to its previous length).
    std::uint64_t append(double sensor_time, std::span<const EditChange> changes);

    // Empties the journal once its changes are safe in a saved session: the file is atomically
    // replaced by a fresh header (sequence numbers continue). With keep_previous, the old
    // journal is first kept as "<path>.1" (replacing an older one). A crash between saving the
    // session and rotate() only replays changes the session already has (edits are idempotent).
    void rotate(bool keep_previous = false);

    // Reads a journal without opening it for writing. Throws IoError if the file cannot be read
    // or line 1 is not a valid journal header; record problems are reported, not thrown.
    static JournalReplay replay(const std::filesystem::path& path);

private:
    void openForAppend();
    void closeFd();

    std::filesystem::path m_path;
    double m_resolution = 0.0;
    int m_fd = -1;
    std::uint64_t m_size = 0;
    std::uint64_t m_next_seq = 1;
    JournalReplay m_recovered;
};

}  // namespace augmap
