#include <QtTest>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "io/edit_journal.h"
#include "tst_io_helpers.h"

using namespace augmap;
namespace fs = std::filesystem;

using augmap::test::put;
using augmap::test::slurp;

namespace {
std::vector<EditChange> changes(std::int64_t x, int n) {
    std::vector<EditChange> out;
    for (int i = 0; i < n; ++i)
        out.push_back({{x + i, -x},
                       static_cast<std::int8_t>(i % 3 == 0   ? 100
                                                : i % 3 == 1 ? -100
                                                             : 0)});
    return out;
}
}  // namespace

class TstSessionJournal : public QObject {
    Q_OBJECT
    QTemporaryDir m_tmp;
    fs::path dir() const { return m_tmp.path().toStdString(); }

private slots:
    void appendAndReplay() {
        const fs::path p = dir() / "a.journal";
        {
            EditJournal j(p, 0.05);
            QVERIFY(j.recovered().records.empty());
            QCOMPARE(j.append(1.5, changes(10, 3)), std::uint64_t(1));
            QCOMPARE(j.append(2.5, changes(20, 1)), std::uint64_t(2));
            QCOMPARE(j.append(3.5, {}), std::uint64_t(3));
        }
        const JournalReplay r = EditJournal::replay(p);
        QCOMPARE(r.resolution, 0.05);
        QCOMPARE(r.records.size(), std::size_t(3));
        QVERIFY(r.corrupt.empty());
        QVERIFY(!r.torn_tail);
        QCOMPARE(r.next_seq, std::uint64_t(4));
        QCOMPARE(r.records[0].sensor_time, 1.5);
        QVERIFY(r.records[0].changes == changes(10, 3));
        EditLayer layer(0.05);
        layer.set({12, -10}, 100);  // the journal's last word on (12, -10) is "none"
        r.applyTo(layer);
        QCOMPARE(layer.get({10, -10}), kEditOccupied);
        QCOMPARE(layer.get({11, -10}), kEditFree);
        QCOMPARE(layer.get({12, -10}), kEditNone);
        QCOMPARE(layer.get({20, -20}), kEditOccupied);
        // Reopening continues the sequence.
        EditJournal j(p, 0.05);
        QCOMPARE(j.recovered().records.size(), std::size_t(3));
        QCOMPARE(j.append(4.0, changes(30, 2)), std::uint64_t(4));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 j.append(5.0, std::vector<EditChange>{{{0, 0}, 50}}));
    }
    void tornLastRecordIsCutOff() {
        const fs::path p = dir() / "torn.journal";
        {
            EditJournal j(p, 0.05);
            for (int i = 0; i < 5; ++i) j.append(i, changes(i * 10, 4));
        }
        // A crash in the middle of the sixth write.
        const std::string whole = slurp(p);
        put(p, whole + "1a2b3c4d {\"seq\":6,\"t\":5,\"c\":[[1,");
        JournalReplay r = EditJournal::replay(p);
        QCOMPARE(r.records.size(), std::size_t(5));
        QVERIFY(r.torn_tail);
        QVERIFY(r.corrupt.empty());
        QCOMPARE(r.valid_bytes, std::uint64_t(whole.size()));
        {
            EditJournal j(p, 0.05);
            QVERIFY(j.recovered().torn_tail);
            QCOMPARE(fs::file_size(p), std::uintmax_t(whole.size()));  // cut back to the clean end
            QCOMPARE(j.append(9.0, changes(1, 1)), std::uint64_t(6));
        }
        r = EditJournal::replay(p);
        QCOMPARE(r.records.size(), std::size_t(6));
        QVERIFY(!r.torn_tail);
        QVERIFY(r.corrupt.empty());
        // A torn header (crash while creating the journal) starts a fresh journal.
        put(dir() / "h.journal", "0123");
        EditJournal fresh(dir() / "h.journal", 0.05);
        QCOMPARE(fresh.append(0.0, changes(0, 1)), std::uint64_t(1));
    }
    void corruptRecordsAreReportedByLine() {
        const fs::path p = dir() / "bad.journal";
        {
            EditJournal j(p, 0.1);
            for (int i = 0; i < 4; ++i) j.append(i, changes(i, 2));
        }
        std::string text = slurp(p);
        // Flip a digit inside record 2 (line 3): its checksum no longer matches.
        std::size_t line3 = 0;
        for (int n = 0; n < 2; ++n) line3 = text.find('\n', line3) + 1;
        const std::size_t digit = text.find("\"t\":1", line3) + 4;
        text[digit] = '7';
        // Line 5 (record 4) becomes garbage with a newline.
        std::size_t line5 = 0;
        for (int n = 0; n < 4; ++n) line5 = text.find('\n', line5) + 1;
        text = text.substr(0, line5) + "garbage\n";
        put(p, text);
        const JournalReplay r = EditJournal::replay(p);
        QCOMPARE(r.records.size(), std::size_t(2));
        QCOMPARE(r.records[0].seq, std::uint64_t(1));
        QCOMPARE(r.records[1].seq, std::uint64_t(3));
        QCOMPARE(r.corrupt.size(), std::size_t(2));
        QCOMPARE(r.corrupt[0].line, 3);
        QVERIFY(r.corrupt[0].message.find("checksum mismatch") != std::string::npos);
        QCOMPARE(r.corrupt[1].line, 5);
        QVERIFY(!r.torn_tail);
        // Not a journal at all, or another resolution: refused.
        put(dir() / "not.journal", "hello\nworld\n");
        try {
            EditJournal::replay(dir() / "not.journal");
            QFAIL("no IoError");
        } catch (const IoError& e) {
            QCOMPARE(e.line(), 1);
            QVERIFY2(std::string(e.what()).find("not.journal:1: is not an augmap edit journal") !=
                         std::string::npos,
                     e.what());
        }
        QVERIFY_THROWS_EXCEPTION(IoError, EditJournal(p, 0.05));
        QVERIFY_THROWS_EXCEPTION(IoError, EditJournal::replay(dir() / "missing.journal"));
        std::ofstream(dir() / "plain") << "x";
        QVERIFY_THROWS_EXCEPTION(IoError, EditJournal(dir() / "plain" / "j", 0.05));
    }
    void rotateAfterSave() {
        const fs::path p = dir() / "rot.journal";
        EditJournal j(p, 0.05);
        j.append(1.0, changes(1, 2));
        j.append(2.0, changes(5, 2));
        j.rotate(true);
        QCOMPARE(EditJournal::replay(p).records.size(), std::size_t(0));
        QCOMPARE(EditJournal::replay(p).next_seq, std::uint64_t(3));
        fs::path previous = p;
        previous += ".1";
        QCOMPARE(EditJournal::replay(previous).records.size(), std::size_t(2));
        QCOMPARE(j.append(3.0, changes(9, 1)), std::uint64_t(3));
        const JournalReplay r = EditJournal::replay(p);
        QCOMPARE(r.records.size(), std::size_t(1));
        QCOMPARE(r.records[0].seq, std::uint64_t(3));
        j.rotate();
        QCOMPARE(EditJournal::replay(p).records.size(), std::size_t(0));
        QCOMPARE(EditJournal::replay(previous).records.size(), std::size_t(2));  // untouched
    }
    void acknowledgedSurvivesKill9() {
        const fs::path p = dir() / "kill.journal";
        { EditJournal create(p, 0.05); }
        int fds[2];
        QCOMPARE(::pipe(fds), 0);
        const pid_t pid = ::fork();
        QVERIFY(pid >= 0);
        if (pid == 0) {  // child: append until killed, acknowledging each sequence number
            ::close(fds[0]);
            EditJournal j(p, 0.05);
            const auto batch = changes(7, 200);
            for (;;) {
                const std::uint64_t seq = j.append(0.5, batch);
                if (::write(fds[1], &seq, sizeof seq) != sizeof seq) ::_exit(1);
            }
        }
        ::close(fds[1]);
        std::uint64_t acked = 0, seq = 0;
        while (acked < 30 && ::read(fds[0], &seq, sizeof seq) == sizeof seq) acked = seq;
        ::kill(pid, SIGKILL);
        while (::read(fds[0], &seq, sizeof seq) == sizeof seq) acked = seq;  // drain
        ::close(fds[0]);
        int status = 0;
        ::waitpid(pid, &status, 0);
        QVERIFY(WIFSIGNALED(status));
        const JournalReplay r = EditJournal::replay(p);
        QVERIFY(r.corrupt.empty());
        QVERIFY(r.records.size() >= acked);  // every acknowledged record is there
        for (std::size_t i = 0; i < r.records.size(); ++i)
            QCOMPARE(r.records[i].seq, std::uint64_t(i + 1));
        EditJournal again(p, 0.05);
        QCOMPARE(again.append(1.0, changes(1, 1)), std::uint64_t(r.records.size() + 1));
    }
};

QTEST_APPLESS_MAIN(TstSessionJournal)
#include "tst_session_journal.moc"
