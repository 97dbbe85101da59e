// The real Main.qml, offscreen, fed with synthetic snapshots (no simulator): the quit prompt,
// the save dialog, the status bar under a still pointer, the health panel beside the map, the
// toolbar and menus at 1280 px, the view mode.
#include <QtQml/qqmlextensionplugin.h>
#include <QApplication>
#include <QQmlApplicationEngine>
#include <QQuickItem>
#include <QQuickWindow>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "io/session.h"
#include "session_controller.h"
#include "snapshot_builder.h"

Q_IMPORT_QML_PLUGIN(Augmap_CorePlugin)
Q_IMPORT_QML_PLUGIN(Augmap_UiPlugin)

using namespace augmap;

namespace {

// A 40 x 30 map, free but a wall column at x = 20 (and `extra` occupied), with the given health.
MapSnapshotPtr snapshot(double stamp, double neff, std::vector<CellIndex> extra = {}) {
    GridInfo info;
    info.width = 40;
    info.height = 30;
    OccupancyGrid g(info, 0);
    for (int y = 0; y < 30; ++y) g.set(20, y, 100);
    for (const CellIndex& c : extra) g.set(c, 100);
    Session session;
    session.robot_map = g;
    session.edits = EditLayer(info.resolution);
    session.trajectory = {{0.0, {0.5, 0.5, 0.0}}, {stamp, {0.5, 0.5, 0.0}}};
    MapUpdate u = sessionUpdate(session, stamp);
    u.scans_processed = static_cast<std::size_t>(stamp * 10);
    u.map_updates = 2;
    u.health.particles = 30;
    u.health.neff = neff;
    u.health.match_score = neff * 10;
    SnapshotBuilder b;
    return b.build(std::move(u), 0, 0);
}

}  // namespace

class TstMainWindow : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::unique_ptr<QQmlApplicationEngine> m_engine;
    QQuickWindow* m_window = nullptr;
    SessionController* m_session = nullptr;

    template <typename T = QQuickItem>
    T* find(const char* name) {
        T* o = m_window->findChild<T*>(QString::fromLatin1(name));
        if (!o) qWarning("no object named %s", name);
        return o;
    }
    QQuickItem* grid() { return m_window->property("grid").value<QQuickItem*>(); }
    QObject* actions() { return m_window->property("actions").value<QObject*>(); }
    void trigger(const char* action) {
        QObject* a = actions()->property(action).value<QObject*>();
        QVERIFY(a);
        QMetaObject::invokeMethod(a, "trigger");
    }

private slots:
    void init() {
        QVERIFY(m_dir.isValid());
        qputenv("AUGMAP_STATE_DIR", m_dir.filePath("state").toUtf8());
        QDir(m_dir.filePath("state")).removeRecursively();
        m_engine = std::make_unique<QQmlApplicationEngine>();
        m_engine->addImportPath(QStringLiteral("qrc:/qt/qml"));
        m_engine->setInitialProperties({{QStringLiteral("autoStart"), false}});
        m_engine->load(QUrl(QStringLiteral("qrc:/qt/qml/Augmap/Ui/Main.qml")));
        QVERIFY(!m_engine->rootObjects().isEmpty());
        m_window = qobject_cast<QQuickWindow*>(m_engine->rootObjects().first());
        QVERIFY(m_window);
        m_window->resize(1280, 800);
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        m_session = m_window->property("session").value<SessionController*>();
        QVERIFY(m_session);
        m_session->presentSnapshot(snapshot(1.0, 3.0));
        QTRY_VERIFY(grid()->property("hasMap").toBool());
        QMetaObject::invokeMethod(grid(), "fitMap");
    }
    void cleanup() {
        m_window = nullptr;
        m_session = nullptr;
        m_engine.reset();
    }

    // Defect 2: quitting with unsaved (even unsent) edits asks save / discard / cancel.
    void quitAsksWhenEditsAreUnsaved() {
        QVERIFY(!m_window->title().startsWith('*'));
        m_session->editLayer()->applyChanges({{{3, 3}, kEditOccupied}});
        QVERIFY(m_session->unsavedEdits());
        QTRY_VERIFY(m_window->title().startsWith('*'));  // the unsaved mark
        trigger("quit");
        QObject* dialog = find<QObject>("quitDialog");
        QTRY_VERIFY(dialog->property("visible").toBool());
        QVERIFY(m_window->isVisible());
        QMetaObject::invokeMethod(dialog, "reject");  // Cancel
        QTRY_VERIFY(!dialog->property("visible").toBool());
        QVERIFY(m_window->isVisible());
        m_window->close();  // the window manager's close button asks too
        QTRY_VERIFY(dialog->property("visible").toBool());
        QVERIFY(m_window->isVisible());
        QMetaObject::invokeMethod(dialog, "discarded");  // Discard
        QTRY_VERIFY(!m_window->isVisible());
        QVERIFY(!m_session->unsavedEdits());
    }
    void quitWithoutEditsDoesNotAsk() {
        trigger("quit");
        QTRY_VERIFY(!m_window->isVisible());
    }

    // Defect 5: a real save dialog: a path field, Save enabled once a name is typed, Enter saves
    // (the default suffix added), the session file written.
    void saveDialogSavesOnEnter() {
        m_session->editLayer()->applyChanges({{{3, 3}, kEditOccupied}});
        trigger("saveAs");
        QObject* dialog = find<QObject>("saveSessionDialog");
        QTRY_VERIFY(dialog->property("opened").toBool());
        QQuickItem* field = find("pathField");
        QQuickItem* save = find("saveButton");
        QVERIFY(field && save);
        QVERIFY(field->property("text").toString().endsWith(".augmap"));
        QCOMPARE(save->property("text").toString(), QStringLiteral("Save"));
        field->setProperty("text", QString());
        QVERIFY(!save->isEnabled());
        const QString path = m_dir.filePath("typed");
        field->setProperty("text", path);
        QVERIFY(save->isEnabled());
        field->forceActiveFocus();
        QTest::keyClick(m_window, Qt::Key_Return);
        QTRY_VERIFY(QFile::exists(path + ".augmap"));
        QTRY_VERIFY(!dialog->property("visible").toBool());
        QCOMPARE(m_session->sessionFile(), path + ".augmap");
        QVERIFY(!m_session->unsavedEdits());
        QVERIFY(!m_window->title().startsWith('*'));
    }

    // Defect 11: the status bar says what the cell holds in words, and follows a new map under
    // a pointer that does not move.
    void statusBarIsReadableAndFollowsTheMap() {
        QQuickItem* g = grid();
        const QPointF cell = [&] {
            QPointF p;
            QMetaObject::invokeMethod(g, "itemPointOfCell", Q_RETURN_ARG(QPointF, p),
                                      Q_ARG(int, 10), Q_ARG(int, 10));
            return p;
        }();
        const QPoint at = g->mapToScene(cell).toPoint();
        QTest::mouseMove(m_window, at + QPoint(1, 0));
        QTest::mouseMove(m_window, at);
        QQuickItem* label = find("cursorLabel");
        QTRY_VERIFY2(label->property("text").toString().contains("merged: free"),
                     qPrintable(label->property("text").toString()));
        QVERIFY(!label->property("text").toString().contains("H "));
        m_session->presentSnapshot(snapshot(2.0, 3.0, {{10, 10}}));  // the cell is now a wall
        QTRY_VERIFY2(label->property("text").toString().contains("merged: occupied"),
                     qPrintable(label->property("text").toString()));
        // An edit under the still pointer shows too.
        m_session->editLayer()->applyChanges({{{10, 10}, kEditFree}});
        QTRY_VERIFY2(label->property("text").toString().contains("deleted by you"),
                     qPrintable(label->property("text").toString()));
    }

    // Defect 11: the health panel lies outside the map and keeps its width as numbers grow.
    void healthPanelBesideTheMapWithFixedWidths() {
        QQuickItem* panel = find("healthPanel");
        QQuickItem* neff = find("neffLabel");
        QQuickItem* edits = find("editsLabel");
        QVERIFY(panel && neff && edits);
        const QRectF map = grid()->mapRectToScene(QRectF(0, 0, grid()->width(), grid()->height()));
        const QRectF box = panel->mapRectToScene(QRectF(0, 0, panel->width(), panel->height()));
        QVERIFY2(!map.intersects(box), "the health panel covers the map");
        const qreal w = neff->width(), x = edits->x();
        m_session->presentSnapshot(snapshot(3.0, 2999.9));
        QTRY_COMPARE(neff->property("text").toString(), QStringLiteral("2999.9"));
        QCOMPARE(neff->width(), w);
        std::vector<EditChange> many;
        for (int i = 0; i < 400; ++i) many.push_back({{i % 40, i / 40}, kEditOccupied});
        m_session->editLayer()->applyChanges(many);
        QCOMPARE(edits->x(), x);
    }

    // Defect 9: at 1280 px the toolbar is one row; the brush box shows its whole text; the
    // progress bar sits in the status bar; menu items fit their menu and show their shortcuts.
    void toolbarAndMenusFitAt1280() {
        QQuickItem* row = find("toolRow");
        QVERIFY(row);
        if (qEnvironmentVariableIsSet("AUGMAP_SHOT")) {
            m_window->grabWindow().save(qEnvironmentVariable("AUGMAP_SHOT"));
            for (QQuickItem* k : row->childItems())
                qInfo() << k->objectName() << k->metaObject()->className() << k->width();
        }
        QVERIFY2(row->implicitWidth() <= 1280, qPrintable(QString::number(row->implicitWidth())));
        const auto kids = row->childItems();
        for (QQuickItem* k : kids)
            if (k->isVisible() && k->width() > 0)
                QCOMPARE(k->y() + k->height() / 2, row->height() / 2);
        QQuickItem* brush = find("brushBox");
        QQuickItem* text = brush->property("contentItem").value<QQuickItem*>();
        QVERIFY2(text->implicitWidth() <= text->width() + 0.5,
                 qPrintable(QString("%1 > %2").arg(text->implicitWidth()).arg(text->width())));
        QQuickItem* progress = find("progressBar");
        QQuickItem* footer = m_window->property("footer").value<QQuickItem*>();
        QVERIFY(progress && footer && footer->isAncestorOf(progress));

        int withShortcut = 0;
        const auto items = m_window->findChildren<QQuickItem*>();
        for (QQuickItem* item : items) {
            if (!item->inherits("QQuickMenuItem")) continue;
            QObject* menu = item->property("menu").value<QObject*>();
            if (!menu) continue;
            const qreal room = menu->property("width").toReal() -
                               menu->property("leftPadding").toReal() -
                               menu->property("rightPadding").toReal();
            QVERIFY2(item->implicitWidth() <= room + 0.5,
                     qPrintable(item->property("text").toString() + " is cut off"));
            const QString keys = item->property("shortcutText").toString();
            if (item->property("text").toString() == "&Undo")
                QCOMPARE(keys, QStringLiteral("Ctrl+Z"));
            withShortcut += !keys.isEmpty();
        }
        QVERIFY2(withShortcut >= 20, qPrintable(QString::number(withShortcut)));
        if (qEnvironmentVariableIsSet("AUGMAP_SHOT")) {  // a look at a menu, for the eye
            for (QObject* m : m_window->findChildren<QObject*>())
                if (m->inherits("QQuickMenu") && m->property("title").toString() == "&View")
                    QMetaObject::invokeMethod(m, "open");
            QTest::qWait(300);
            m_window->grabWindow().save(qEnvironmentVariable("AUGMAP_SHOT") + ".menu.png");
        }
    }

    // The Robot menu lists every mapper kind the engine names; the one chosen is the next run's
    // and the health panel shows it (no run yet); it is kept in the settings.
    void robotMenuChoosesTheMapper() {
        QObject* rbpf = find<QObject>("mapperItem_rbpf");
        QObject* graph = find<QObject>("mapperItem_graph");
        QVERIFY(rbpf && graph && find<QObject>("mapperItem_odometry"));
        QVERIFY(graph->property("text").toString().contains("pose graph"));
        QObject* action = graph->property("action").value<QObject*>();
        QVERIFY(action);
        QMetaObject::invokeMethod(action, "trigger");
        QCOMPARE(m_session->run()->mapperName(), QStringLiteral("graph"));
        QVERIFY(graph->property("checked").toBool());
        QVERIFY(!rbpf->property("checked").toBool());
        QQuickItem* label = find("mapperLabel");
        QTRY_COMPARE(label->property("text").toString(), QStringLiteral("pose graph"));
        QSettings settings(m_dir.filePath("state") + "/settings.ini", QSettings::IniFormat);
        QCOMPARE(settings.value("mapper").toString(), QStringLiteral("graph"));
    }

    // The view mode is an enum of the session, and the view follows it.
    void viewModeIsAnEnum() {
        trigger("viewSide");
        QCOMPARE(m_session->viewMode(), SessionController::ViewMode::SideBySide);
        QQuickItem* robot = find("robotGrid");
        QTRY_VERIFY(robot->isVisible());
        trigger("viewMerged");
        QTRY_VERIFY(!robot->isVisible());
    }

    // Plots: the history becomes chart points.
    void plotsShowTheHistory() {
        for (int i = 2; i < 8; ++i) m_session->presentSnapshot(snapshot(i, 10.0 + i));
        QCOMPARE(m_session->status()->samples(), 7);
        trigger("plots");
        QObject* plots = m_engine->rootObjects().first()->findChild<QObject*>("plotsWindow");
        QVERIFY(plots);
        QTRY_VERIFY(plots->property("visible").toBool());
        QTRY_COMPARE(plots->property("copied").toInt(), 7);
        const QVariantList neff = m_session->status()->series("neff");
        QCOMPARE(neff.size(), 7);
        QCOMPARE(neff.last().toPointF().y(), 17.0);
    }
};

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM",
            qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen" : qgetenv("QT_QPA_PLATFORM"));
    qputenv("QT_QUICK_CONTROLS_STYLE", "Basic");
    QApplication app(argc, argv);
    TstMainWindow t;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&t, argc, argv);
}
#include "tst_main_window.moc"
