// augmap: the desktop application. Loads Augmap.Ui's Main.qml on the built-in lab simulation,
// a scenario (--scenario NAME) or a CARMEN log given as an argument.
#include <QtQml/qqmlextensionplugin.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QQmlApplicationEngine>
#include <QQuickStyle>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include "core/process_stats.h"
#include "pipeline/source_spec.h"

Q_IMPORT_QML_PLUGIN(Augmap_CorePlugin)
Q_IMPORT_QML_PLUGIN(Augmap_UiPlugin)

namespace {

// True when Qt would have a screen to show a window on.
bool haveDisplay() {
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    if (!platform.isEmpty()) return true;  // the user chose (offscreen, vnc, eglfs, ...)
    return !qEnvironmentVariableIsEmpty("DISPLAY") ||
           !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

}  // namespace

int main(int argc, char* argv[]) {
    augmap::keepLargeBlocksInHeap();
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "--version" || a == "-v") {
            std::printf("augmap %s\n", AUGMAP_VERSION);
            return 0;
        }
    }
    if (!haveDisplay()) {
        std::fprintf(stderr,
                     "augmap: no display found (neither DISPLAY nor WAYLAND_DISPLAY is set).\n"
                     "  Run headless instead:   augmap-cli run --scenario lab --out /tmp/lab-map\n"
                     "  Or with a virtual one:  xvfb-run -a augmap\n"
                     "  Or offscreen (no window): QT_QPA_PLATFORM=offscreen augmap\n");
        return 1;
    }

    // QApplication, not QGuiApplication: the plots are Qt Charts, built on Graphics View.
    QApplication app(argc, argv);
    QGuiApplication::setApplicationName(QStringLiteral("augmap"));
    QGuiApplication::setOrganizationName(QStringLiteral("augmap"));
    QGuiApplication::setApplicationVersion(QStringLiteral(AUGMAP_VERSION));
    QGuiApplication::setDesktopFileName(QStringLiteral("augmap"));
    QQuickStyle::setStyle(QStringLiteral("Basic"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Human-in-the-loop augmented 2D mapping"));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption scenario({QStringLiteral("s"), QStringLiteral("scenario")},
                                QStringLiteral("Simulated scenario to map (default: lab)."),
                                QStringLiteral("name"), QStringLiteral("lab"));
    QCommandLineOption mapper(
        QStringLiteral("mapper"),
        QStringLiteral("Mapper of the first run: %1 (default: the one chosen last, rbpf at first).")
            .arg(QString::fromStdString(augmap::mapperKindNames())),
        QStringLiteral("kind"));
    QCommandLineOption quitAfter(QStringLiteral("quit-after"),
                                 QStringLiteral("Quit after this many seconds (smoke tests)."),
                                 QStringLiteral("seconds"));
    parser.addOptions({scenario, mapper, quitAfter});
    parser.addPositionalArgument(QStringLiteral("log"),
                                 QStringLiteral("CARMEN log to replay (.log, .clf, .gz)."));
    parser.process(app);

    QQmlApplicationEngine engine;
    engine.addImportPath(QStringLiteral("qrc:/qt/qml"));
    const QStringList positional = parser.positionalArguments();
    engine.setInitialProperties({
        {QStringLiteral("startupScenario"), parser.value(scenario)},
        {QStringLiteral("startupLog"),
         positional.isEmpty() ? QString() : QDir::current().absoluteFilePath(positional.first())},
        {QStringLiteral("startupMapper"), parser.value(mapper)},
    });
    QObject::connect(
        &engine, &QQmlApplicationEngine::objectCreationFailed, &app,
        [] { QCoreApplication::exit(1); }, Qt::QueuedConnection);
    engine.load(QUrl(QStringLiteral("qrc:/qt/qml/Augmap/Ui/Main.qml")));
    if (engine.rootObjects().isEmpty()) return 1;
    if (parser.isSet(quitAfter)) {
        const int ms = static_cast<int>(parser.value(quitAfter).toDouble() * 1000);
        QTimer::singleShot(ms, &app, &QCoreApplication::quit);
    }
    return app.exec();
}
