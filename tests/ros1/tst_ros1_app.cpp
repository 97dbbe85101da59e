// The app's side of the ROS 1 link against the real middleware: a SessionController connected to
// a rosmaster on a free port (File > Connect to ROS... calls connectRos), a simulated bag played
// with --clock: snapshots arrive, the connection panel's status reports the link, and an edit
// made through the edit layer (the tools' model) and sent reaches /map at the next publication.
#include <QProcess>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QtTest>

#include "ros_link_status.h"
#include "session_controller.h"

using namespace augmap;

class TestRos1App : public QObject {
    Q_OBJECT

    QString m_state = QStringLiteral(AUGMAP_ROS1_APP_STATE);
    QString m_uri;
    QProcess m_master, m_play;

    static bool run(const QString& program, const QStringList& args, int timeout_ms = 60000) {
        QProcess p;
        p.setProcessChannelMode(QProcess::ForwardedOutputChannel);
        p.start(program, args);
        return p.waitForFinished(timeout_ms) && p.exitStatus() == QProcess::NormalExit &&
               p.exitCode() == 0;
    }
    bool masterUp() const {
        return run(QStringLiteral("/usr/bin/python3"),
                   {QStringLiteral("-c"),
                    QStringLiteral("import sys, xmlrpc.client; "
                                   "xmlrpc.client.ServerProxy(sys.argv[1]).getPid('/t')"),
                    m_uri},
                   5000);
    }

private slots:
    void initTestCase() {
        QDir(m_state).removeRecursively();
        QVERIFY(QDir().mkpath(m_state));
        QTcpServer probe;
        QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
        const quint16 port = probe.serverPort();
        probe.close();
        m_uri = QStringLiteral("http://127.0.0.1:%1").arg(port);
        qputenv("ROS_MASTER_URI", m_uri.toUtf8());
        qputenv("ROS_HOSTNAME", "127.0.0.1");
        qputenv("ROS_IP", "127.0.0.1");
        qputenv("ROS_HOME", (m_state + "/ros_home").toUtf8());
        qputenv("ROS_LOG_DIR", (m_state + "/ros_log").toUtf8());
        qputenv("AUGMAP_STATE_DIR", (m_state + "/app_state").toUtf8());
        m_master.setStandardOutputFile(m_state + "/rosmaster.log");
        m_master.start(QStringLiteral("/usr/bin/python3"),
                       {QStringLiteral("/usr/bin/rosmaster"), QStringLiteral("--core"),
                        QStringLiteral("-p"), QString::number(port)});
        QTRY_VERIFY_WITH_TIMEOUT(masterUp(), 20000);
        const QString stream = m_state + "/stream.jsonl";
        QVERIFY(run(QStringLiteral(AUGMAP_ROS1_HELPER),
                    {QStringLiteral("dump"), QStringLiteral("lab"), QStringLiteral("1"), stream,
                     QStringLiteral("40")}));
        QVERIFY(run(QStringLiteral("/usr/bin/python3"),
                    {QStringLiteral(AUGMAP_ROS1_MAKE_BAG), stream, m_state + "/input.bag"}));
        QVERIFY(run(QStringLiteral("/usr/bin/python3"),
                    {QStringLiteral("-c"),
                     QStringLiteral("import sys, xmlrpc.client; xmlrpc.client.ServerProxy("
                                    "sys.argv[1]).setParam('/t', '/use_sim_time', True)"),
                     m_uri}));
    }

    void snapshotsArriveAndEditsReachMap() {
        SessionController s;
        RosLinkStatus link;
        QVERIFY(link.available());
        s.connectRos(m_uri, {{QStringLiteral("scan_topic"), QStringLiteral("scan")}});
        // The node is up once /map is advertised: then play the bag.
        QTRY_VERIFY_WITH_TIMEOUT(link.active() && link.connected(), 20000);
        m_play.setStandardOutputFile(m_state + "/rosbag.log");
        m_play.start(QStringLiteral("/usr/bin/python3"),
                     {QStringLiteral("/usr/bin/rosbag"), QStringLiteral("play"),
                      QStringLiteral("--clock"), QStringLiteral("-r"), QStringLiteral("4"),
                      QStringLiteral("-q"), m_state + "/input.bag"});
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot() && s.latestSnapshot()->scans_processed > 50,
                                 60000);
        QVERIFY2(s.lastError().isEmpty(), qPrintable(s.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(link.scanRate() > 1.0 && link.tfRate() > 1.0, 10000);
        QVERIFY(link.odometryAge() >= 0.0 && link.odometryAge() < 5.0);
        QTRY_VERIFY_WITH_TIMEOUT(link.scansReceived() > 50, 5000);  // polled twice a second

        // An edit through the tools' model: a free cell forced occupied, sent to the merger.
        const OccupancyGrid g = s.latestSnapshot()->robot->toGrid();
        std::optional<CellIndex> free;
        for (int y = g.height() / 3; y < 2 * g.height() / 3 && !free; ++y)
            for (int x = g.width() / 3; x < 2 * g.width() / 3 && !free; ++x)
                if (g.at(x, y) >= 0 && g.at(x, y) < 20) free = CellIndex{x, y};
        QVERIFY(free);
        const double wx = g.info().cellCenterX(free->x), wy = g.info().cellCenterY(free->y);
        s.editLayer()->applyChanges({{g.info().toWorldCell(*free), 100}});
        s.sendMap();
        QTRY_COMPARE_WITH_TIMEOUT(s.acknowledgedRevision(), s.editLayer()->revision(), 5000);
        QVERIFY(run(QStringLiteral("/usr/bin/python3"),
                    {QStringLiteral(AUGMAP_ROS1_MAP_CHECK), QString::number(wx, 'f', 4),
                     QString::number(wy, 'f', 4), QStringLiteral("100"), QStringLiteral("20")},
                    40000));
        m_play.kill();
        m_play.waitForFinished(5000);
    }

    void cleanupTestCase() {
        if (m_play.state() != QProcess::NotRunning) {
            m_play.kill();
            m_play.waitForFinished(5000);
        }
        m_master.terminate();
        if (!m_master.waitForFinished(5000)) m_master.kill();
    }
};

QTEST_GUILESS_MAIN(TestRos1App)
#include "tst_ros1_app.moc"
