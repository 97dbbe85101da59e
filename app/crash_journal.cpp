#include "crash_journal.h"

#include <unordered_set>

#include "io/atomic_file.h"

namespace augmap {

namespace {
std::filesystem::path aside(const std::filesystem::path& p) {
    return p.string() + ".1";
}
}  // namespace

CrashJournal::CrashJournal(std::filesystem::path dir, QObject* parent)
    : QObject(parent), m_dir(std::move(dir)) {
    check();
}

void CrashJournal::check() {
    m_recoverable = 0;
    m_recoverable_source.clear();
    std::error_code ec;
    if (!std::filesystem::exists(path(), ec)) return;
    try {
        const JournalReplay replay = EditJournal::replay(path());
        std::unordered_set<WorldCell, WorldCellHash> cells;
        for (const JournalRecord& r : replay.records)
            for (const EditChange& c : r.changes) cells.insert(c.cell);
        const nlohmann::json src = nlohmann::json::parse(readFileBytes(sourcePath()));
        std::string where = src.value("session", std::string());
        if (where.empty()) where = src.at("location").get<std::string>();
        m_recoverable = static_cast<int>(cells.size());
        m_recoverable_source = QString::fromStdString(where);
    } catch (const std::exception&) {
        // A journal that does not say (or cannot say) whose edits it holds is never offered:
        // restoring it onto some other source would put the edits in the wrong places.
        m_recoverable = 0;
        keepAside();
    }
    if (m_recoverable == 0) removeFiles();
    emit recoveryChanged();
}

void CrashJournal::keepAside() {
    std::error_code ec;
    std::filesystem::rename(path(), aside(path()), ec);
    std::filesystem::rename(sourcePath(), aside(sourcePath()), ec);
}

void CrashJournal::removeFiles() {
    std::error_code ec;
    std::filesystem::remove(path(), ec);
    std::filesystem::remove(sourcePath(), ec);
}

void CrashJournal::beginRun(nlohmann::json source) {
    if (m_recoverable > 0) discardRecovered();  // kept aside, never overwritten
    endRun();
    m_source = std::move(source);
}

void CrashJournal::append(double t, const std::vector<EditChange>& changes, double resolution) {
    if (changes.empty()) return;
    if (!m_journal) {
        std::error_code ec;
        std::filesystem::create_directories(m_dir, ec);
        removeFiles();
        // The source first: a journal never exists without the name of its source.
        writeFileAtomic(sourcePath(), m_source.dump());
        m_journal.emplace(path(), resolution);
    }
    m_journal->append(t, changes);
    m_unsaved = true;
}

void CrashJournal::markSaved() {
    if (m_journal) m_journal->rotate();
    m_unsaved = false;
}

void CrashJournal::endRun() {
    if (!m_journal) return;
    m_journal.reset();
    if (m_unsaved)
        keepAside();
    else
        removeFiles();
    m_unsaved = false;
}

CrashJournal::Recovered CrashJournal::takeRecovered() {
    Recovered r;
    r.replay = EditJournal::replay(path());
    r.source = nlohmann::json::parse(readFileBytes(sourcePath()));
    // The restored run appends to a fresh journal of its own (restored edits are sent again).
    keepAside();
    m_recoverable = 0;
    m_recoverable_source.clear();
    emit recoveryChanged();
    return r;
}

void CrashJournal::discardRecovered() {
    keepAside();
    m_recoverable = 0;
    m_recoverable_source.clear();
    emit recoveryChanged();
}

}  // namespace augmap
