#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "io/edit_journal.h"

namespace augmap {

// The crash journal of the current run: every edit sent to the merger is appended (fsync'd)
// before it is sent. The journal and the description of its run's source are written together
// (edits.journal + edits.journal.source.json) and leave together, so a journal always names the
// source its edits belong to and is never offered for another one. A run replaced by another
// keeps its unsaved journal aside as edits.journal.1; a clean end leaves nothing to restore.
class CrashJournal : public QObject {
    Q_OBJECT
    QML_ELEMENT
    QML_UNCREATABLE("CrashJournal is owned by SessionController")
    // Where the journal lives ($AUGMAP_STATE_DIR, else the user's app data folder).
    Q_PROPERTY(QString stateDir READ stateDir CONSTANT)
    // Cells edited in a run that did not end cleanly, ready to restore (0: nothing to offer).
    Q_PROPERTY(int recoverableEdits READ recoverableEdits NOTIFY recoveryChanged)
    // What that run mapped (a scenario, a log path, or a session file).
    Q_PROPERTY(QString recoverableSource READ recoverableSource NOTIFY recoveryChanged)

public:
    explicit CrashJournal(std::filesystem::path dir, QObject* parent = nullptr);

    QString stateDir() const { return QString::fromStdString(m_dir.string()); }
    int recoverableEdits() const { return m_recoverable; }
    QString recoverableSource() const { return m_recoverable_source; }
    std::filesystem::path path() const { return m_dir / "edits.journal"; }
    std::filesystem::path sourcePath() const { return m_dir / "edits.journal.source.json"; }

    // A new run of `source` (its JSON description) begins. The last run's journal is kept
    // aside as <journal>.1 if it holds edits not saved in a session, removed otherwise; a
    // journal still on offer is kept aside too.
    void beginRun(nlohmann::json source);
    // Appends the changes (made at sensor time `t`) durably. Throws on failure.
    void append(double t, const std::vector<EditChange>& changes, double resolution);
    // The run's edits are safe in a session file: the journal is emptied.
    void markSaved();
    // The run ends cleanly (saved, or the operator discarded its edits): nothing is left to
    // restore; unsaved edits are kept aside as <journal>.1.
    void endRun();
    // True when the journal holds edits not saved in a session file.
    bool hasUnsaved() const { return m_unsaved; }

    // The crashed run's source and the edit changes it journaled since its session was last
    // saved or opened (apply them over that session's edits); throws if unreadable.
    struct Recovered {
        nlohmann::json source;
        JournalReplay replay;
    };
    Recovered takeRecovered();
    // Keeps the crashed run's journal aside (<journal>.1) and forgets it.
    Q_INVOKABLE void discardRecovered();

signals:
    void recoveryChanged();

private:
    void check();
    void keepAside();
    void removeFiles();

    std::filesystem::path m_dir;
    std::optional<EditJournal> m_journal;
    nlohmann::json m_source;  // of the current run
    bool m_unsaved = false;
    int m_recoverable = 0;
    QString m_recoverable_source;
};

}  // namespace augmap
