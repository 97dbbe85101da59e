#include <QtTest>

#include <sys/stat.h>

#include <filesystem>
#include <set>
#include <string>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "tst_io_helpers.h"

using namespace augmap;
namespace fs = std::filesystem;

using augmap::test::entries;
using augmap::test::put;
using augmap::test::slurp;

class TstIoAtomic : public QObject {
    Q_OBJECT
private slots:
    void errorMessageFormat() {
        const IoError with_line("map.yaml", "origin must have 3 values [x, y, yaw]", 3);
        QCOMPARE(std::string(with_line.what()),
                 std::string("map.yaml:3: origin must have 3 values [x, y, yaw]"));
        QCOMPARE(with_line.line(), 3);
        QCOMPARE(with_line.file(), fs::path("map.yaml"));
        const IoError no_line("a/b.json", "bad");
        QCOMPARE(std::string(no_line.what()), std::string("a/b.json: bad"));
        const IoError sys = IoError::fromErrno("x", "cannot open", ENOENT);
        QCOMPARE(std::string(sys.what()), std::string("x: cannot open: No such file or directory"));
    }
    void writesAndReplaces() {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        const fs::path f = dir / "map.json";
        writeFileAtomic(f, "first");
        QCOMPARE(slurp(f), std::string("first"));
        ::chmod(f.c_str(), 0640);
        writeFileAtomic(f, std::string(100000, 'x'));
        QCOMPARE(slurp(f), std::string(100000, 'x'));
        struct stat st {};
        QCOMPARE(::stat(f.c_str(), &st), 0);
        QCOMPARE(static_cast<int>(st.st_mode & 07777), 0640);         // permissions kept
        QCOMPARE(entries(dir), (std::set<std::string>{"map.json"}));  // no temp left
        writeFileAtomic(f, "");
        QCOMPARE(fs::file_size(f), std::uintmax_t(0));
    }
    void failureLeavesNothing() {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        put(dir / "plain", "a file, not a folder");
        // Tests run as root, so a read-only folder would not stop us: use a parent that is a file.
        const fs::path bad = dir / "plain" / "map.yaml";
        try {
            writeFileAtomic(bad, "data");
            QFAIL("no IoError");
        } catch (const IoError& e) {
            QCOMPARE(e.file(), bad);
            QVERIFY2(std::string(e.what()).find("Not a directory") != std::string::npos, e.what());
            QVERIFY2(std::string(e.what()).find(bad.string()) != std::string::npos, e.what());
        }
        QCOMPARE(entries(dir), (std::set<std::string>{"plain"}));
        QCOMPARE(slurp(dir / "plain"), std::string("a file, not a folder"));
        // The target is a folder: the rename fails and the temporary is removed.
        fs::create_directory(dir / "taken");
        fs::create_directory(dir / "taken" / "inner");
        QVERIFY_THROWS_EXCEPTION(IoError, writeFileAtomic(dir / "taken", "data"));
        QCOMPARE(entries(dir), (std::set<std::string>{"plain", "taken"}));
        QVERIFY_THROWS_EXCEPTION(IoError, writeFileAtomic(dir / "", "data"));
    }
    void writesASetOrNothing() {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        const std::string a_text = "image bytes", b_text = "yaml text";
        const PendingFile both[] = {{dir / "a.pgm", a_text}, {dir / "a.yaml", b_text}};
        writeFilesAtomic(both);
        QCOMPARE(slurp(dir / "a.pgm"), a_text);
        QCOMPARE(slurp(dir / "a.yaml"), b_text);
        QCOMPARE(entries(dir), (std::set<std::string>{"a.pgm", "a.yaml"}));
        // Second target cannot be replaced (a non-empty folder): the first keeps its old content.
        fs::create_directory(dir / "b.yaml");
        put(dir / "b.yaml" / "x", "x");
        const std::string new_a = "new image";
        const PendingFile failing[] = {{dir / "a.pgm", new_a}, {dir / "b.yaml", b_text}};
        QVERIFY_THROWS_EXCEPTION(IoError, writeFilesAtomic(failing));
        QCOMPARE(slurp(dir / "a.pgm"), a_text);
        QCOMPARE(entries(dir), (std::set<std::string>{"a.pgm", "a.yaml", "b.yaml"}));
        // Second one in an impossible place: nothing new, nothing left behind.
        put(dir / "plain", "p");
        const PendingFile failing2[] = {{dir / "c.pgm", new_a}, {dir / "plain" / "c.yaml", b_text}};
        QVERIFY_THROWS_EXCEPTION(IoError, writeFilesAtomic(failing2));
        QCOMPARE(entries(dir), (std::set<std::string>{"a.pgm", "a.yaml", "b.yaml", "plain"}));
        const PendingFile twice[] = {{dir / "a.pgm", a_text}, {dir / "." / "a.pgm", a_text}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, writeFilesAtomic(twice));
    }
    void readsFiles() {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        put(dir / "f", "hello");
        QCOMPARE(readFileBytes(dir / "f"), std::string("hello"));
        try {
            readFileBytes(dir / "missing");
            QFAIL("no IoError");
        } catch (const IoError& e) {
            QVERIFY2(std::string(e.what()).find("No such file") != std::string::npos, e.what());
        }
        QVERIFY_THROWS_EXCEPTION(IoError, readFileBytes(dir / "f", 4));
        QVERIFY_THROWS_EXCEPTION(IoError, readFileBytes(dir));
    }
};

QTEST_APPLESS_MAIN(TstIoAtomic)
#include "tst_io_atomic.moc"
