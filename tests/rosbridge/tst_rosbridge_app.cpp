// The app's side of rosbridge with real peers on 127.0.0.1, free ports:
//   serving: the session's server (File > Serve rosbridge... calls bridge.serve) gives a roslibjs
//            page the latched /map and the relayed stream; the page's /Edited_map shows in the
//            app's merged map, while mapping and while paused; a port in use is a clear error;
//            the setting comes back with the next start.
//   client:  File > Connect to rosbridge... (connectRosbridge) maps `augmap-cli run --log
//            --rosbridge-listen` (every scan of the log arrives, the map has the CLI's geometry),
//            and a robot's rosbridge server (ROS 2 messages, played by app_peer.js): M goes back
//            on /map, the link is made again when it drops, the connection panel's status says so.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QtTest>

#include "ros_link_status.h"
#include "session_controller.h"

using namespace augmap;

class TestRosbridgeApp : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    static QString peer() { return QStringLiteral(AUGMAP_ROSBRIDGE_TEST_DIR "/app_peer.js"); }

    // Starts `node app_peer.js args` with its output kept.
    static void startPeer(QProcess& p, const QStringList& args) {
        p.setProcessChannelMode(QProcess::SeparateChannels);
        p.start(QStringLiteral(AUGMAP_NODE), QStringList{peer()} + args);
        QVERIFY2(p.waitForStarted(10000), qPrintable(p.errorString()));
    }
    // Waits (spinning the event loop: snapshots keep arriving) for `p` to end well.
    static void finishPeer(QProcess& p, int timeout_ms) {
        QTRY_VERIFY_WITH_TIMEOUT(p.state() == QProcess::NotRunning, timeout_ms);
        QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
                 qPrintable(QString::fromUtf8(p.readAllStandardError())));
    }
    // The line of `p`'s output starting with `word`, split on spaces after it.
    static QStringList said(QProcess& p, const QString& word, QByteArray& out) {
        out += p.readAllStandardOutput();
        for (const QByteArray& line : out.split('\n'))
            if (line.startsWith(word.toUtf8() + ' '))
                return QString::fromUtf8(line).split(' ').mid(1);
        return {};
    }
    static int mergedAt(const MapSnapshotPtr& s, double wx, double wy) {
        if (!s || !s->merged) return -2;
        const GridInfo& info = s->merged->info();
        const int x = static_cast<int>(std::floor((wx - info.origin_x) / info.resolution));
        const int y = static_cast<int>(std::floor((wy - info.origin_y) / info.resolution));
        if (x < 0 || y < 0 || x >= info.width || y >= info.height) return -2;
        return s->merged->toGrid().at(x, y);
    }
    // Has a roslibjs page fill a free cell of M (the k-th); `at`: where. `stream`: the page
    // also gets a relayed scan (the run is not paused).
    static void webEdit(SessionController& s, int k, bool stream, QPointF& at) {
        QProcess p;
        startPeer(p, {QStringLiteral("edit"), s.bridge()->url(), QString::number(k),
                      stream ? QStringLiteral("stream") : QStringLiteral("paused")});
        QTRY_VERIFY_WITH_TIMEOUT(s.bridge()->clients() >= 1 || p.state() == QProcess::NotRunning,
                                 20000);
        finishPeer(p, 90000);
        QByteArray out;
        const QStringList xy = said(p, QStringLiteral("EDITED"), out);
        QVERIFY2(xy.size() == 2, out.constData());
        at = QPointF(xy[0].toDouble(), xy[1].toDouble());
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        qputenv("AUGMAP_STATE_DIR", m_dir.filePath(QStringLiteral("state")).toUtf8());
        qputenv("AUGMAP_CLI", AUGMAP_CLI);  // rosbridge_test_lib.js wants it
    }

    void servesTheSession() {
        {
            SessionController s;
            QVERIFY(!s.bridge()->serving());
            QCOMPARE(s.bridge()->address(), QStringLiteral("127.0.0.1"));  // the defaults
            QCOMPARE(s.bridge()->port(), 9090);
            QVERIFY2(s.bridge()->serve(QStringLiteral("127.0.0.1"), 0),
                     qPrintable(s.bridge()->error()));
            QVERIFY(s.bridge()->serving());
            QVERIFY2(QRegularExpression(QStringLiteral("^ws://127\\.0\\.0\\.1:[1-9][0-9]*$"))
                         .match(s.bridge()->url())
                         .hasMatch(),
                     qPrintable(s.bridge()->url()));
            s.run()->setMapperName(QStringLiteral("odometry"));
            s.run()->setSpeed(1.0);  // still mapping during the first edit
            s.startScenario(QStringLiteral("lab"));
            QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot() && s.latestSnapshot()->map_updates >= 3,
                                     60000);

            // While mapping: the edit arrives through step() and shows at the next publication.
            QPointF a, b;
            webEdit(s, 0, true, a);
            if (QTest::currentTestFailed()) return;
            QVERIFY(s.run()->running() && !s.run()->finished());
            QTRY_COMPARE_WITH_TIMEOUT(mergedAt(s.latestSnapshot(), a.x(), a.y()), 100, 10000);
            QCOMPARE(mergedAt(s.viewSnapshot(), a.x(), a.y()), 100);  // the live view shows it

            // Paused: nothing steps, the worker publishes for the remote edit.
            s.run()->pause();
            webEdit(s, 1, false, b);
            if (QTest::currentTestFailed()) return;
            QTRY_COMPARE_WITH_TIMEOUT(mergedAt(s.latestSnapshot(), b.x(), b.y()), 100, 10000);
            QTRY_VERIFY_WITH_TIMEOUT(s.bridge()->editsReceived() >= 2, 5000);
            QVERIFY2(s.lastError().isEmpty(), qPrintable(s.lastError()));

            // A port in use: a clear error, not serving.
            QTcpServer busy;
            QVERIFY(busy.listen(QHostAddress::LocalHost, 0));
            QSignalSpy errors(&s, &SessionController::errorOccurred);
            QVERIFY(!s.bridge()->serve(QStringLiteral("127.0.0.1"), busy.serverPort()));
            QVERIFY(!s.bridge()->serving());
            QVERIFY2(s.bridge()->error().contains(QStringLiteral("cannot listen on 127.0.0.1:%1")
                                                      .arg(busy.serverPort())),
                     qPrintable(s.bridge()->error()));
            QCOMPARE(errors.count(), 1);
            QVERIFY(s.bridge()->url().isEmpty());
            QVERIFY(s.bridge()->serve(QStringLiteral("127.0.0.1"), 0));  // remembered as on
        }
        {
            SessionController s;  // the next start serves again
            QVERIFY2(s.bridge()->serving(), qPrintable(s.bridge()->error()));
            QCOMPARE(s.bridge()->port(), 0);
            s.bridge()->stopServing();
            QVERIFY(!s.bridge()->serving());
        }
        {
            SessionController s;
            QVERIFY(!s.bridge()->serving());
        }
    }

    void connectsToCliServer() {
        const QString log = m_dir.filePath(QStringLiteral("room.clf"));
        QProcess w;
        startPeer(w, {QStringLiteral("writelog"), log, QStringLiteral("300")});
        finishPeer(w, 30000);

        QProcess cli;
        cli.setProcessChannelMode(QProcess::SeparateChannels);
        cli.start(QStringLiteral(AUGMAP_CLI),
                  {QStringLiteral("run"), QStringLiteral("--log"), log, QStringLiteral("--out"),
                   m_dir.filePath(QStringLiteral("served")), QStringLiteral("--mapper"),
                   QStringLiteral("odometry"), QStringLiteral("--rosbridge-listen"),
                   QStringLiteral("127.0.0.1:0"), QStringLiteral("--rosbridge-wait"),
                   QStringLiteral("1"), QStringLiteral("--quiet")});
        QVERIFY(cli.waitForStarted(10000));
        QByteArray err;
        QString url;
        const QRegularExpression serving(QStringLiteral("rosbridge: serving (ws://\\S+)"));
        QTRY_VERIFY_WITH_TIMEOUT((err += cli.readAllStandardError(),
                                  url = serving.match(QString::fromUtf8(err)).captured(1),
                                  !url.isEmpty() || cli.state() == QProcess::NotRunning),
                                 30000);
        QVERIFY2(!url.isEmpty(), err.constData());

        SessionController s;
        RosLinkStatus link;
        s.run()->setMapperName(QStringLiteral("odometry"));
        // The CLI takes /Edited_map only: no M back here (see connectsToRobot).
        s.connectRosbridge(url, {{QStringLiteral("map_topic"), QString()}});
        QCOMPARE(s.bridge()->connectUrl(), url);  // remembered for the dialog
        QTRY_VERIFY_WITH_TIMEOUT(link.active() && link.connected(), 20000);
        QCOMPARE(link.kind(), QStringLiteral("rosbridge"));
        QCOMPARE(link.endpoint(), url);
        // Every scan of the log arrives and is mapped; the last map was published within the
        // last 0.5 s of sensor time (5 scans): a live stream has no end to publish at.
        QTRY_COMPARE_WITH_TIMEOUT(link.scansQueued(), 300, 90000);
        QCOMPARE(link.scansReceived(), 300);
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot() && s.latestSnapshot()->scans_processed >= 295,
                                 10000);
        QCOMPARE(link.scansDropped(), 0);
        QVERIFY2(s.lastError().isEmpty(), qPrintable(s.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT((err += cli.readAllStandardError(),
                                  err.contains("run finished")), 60000);
        cli.terminate();
        QVERIFY(cli.waitForFinished(20000));
        // The same map: the CLI's metrics give its geometry (the odometry mapper: deterministic).
        QFile f(m_dir.filePath(QStringLiteral("served/metrics.json")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject map = QJsonDocument::fromJson(f.readAll()).object()["map"].toObject();
        s.run()->stop();
        const GridInfo& info = s.latestSnapshot()->robot->info();
        QCOMPARE(info.width, map["width"].toInt());
        QCOMPARE(info.height, map["height"].toInt());
        QCOMPARE(info.resolution, map["resolution"].toDouble());
    }

    void connectsToRobot() {
        QProcess robot;
        startPeer(robot, {QStringLiteral("robot")});
        QByteArray out;
        QStringList listening;
        QTRY_VERIFY_WITH_TIMEOUT(
            !(listening = said(robot, QStringLiteral("LISTENING"), out)).isEmpty(), 20000);
        SessionController s;
        RosLinkStatus link;
        s.run()->setMapperName(QStringLiteral("odometry"));
        s.connectRosbridge(listening[0], {});  // the defaults: /scan, /odom, /tf, M on /map
        QTRY_COMPARE_WITH_TIMEOUT(s.run()->sourceName(), listening[0], 20000);
        finishPeer(robot, 120000);  // it checked M on /map on both links
        QVERIFY(!said(robot, QStringLiteral("MAPS"), out).isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot() && s.latestSnapshot()->scans_processed >= 115,
                                 30000);
        QTRY_COMPARE_WITH_TIMEOUT(link.scansQueued(), 120, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(link.reconnects() >= 1, 5000);
        QCOMPARE(link.kind(), QStringLiteral("rosbridge"));
    }
};

QTEST_GUILESS_MAIN(TestRosbridgeApp)
#include "tst_rosbridge_app.moc"
