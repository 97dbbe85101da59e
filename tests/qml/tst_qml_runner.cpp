// Qt Quick Test runner for augmap's QML tests: adds the static modules and their import path.
#include <QtQml/qqmlextensionplugin.h>
#include <QApplication>
#include <QQmlEngine>
#include <QtQuickTest>

#include "synthetic_map.h"

Q_IMPORT_QML_PLUGIN(Augmap_CorePlugin)
Q_IMPORT_QML_PLUGIN(Augmap_UiPlugin)

class Setup : public QObject {
    Q_OBJECT
public slots:
    void qmlEngineAvailable(QQmlEngine* engine) {
        engine->addImportPath(QStringLiteral("qrc:/qt/qml"));
        qmlRegisterType<augmap::SyntheticMap>("Augmap.Test", 1, 0, "SyntheticMap");
    }
};

// A QApplication, not the QGuiApplication QUICK_TEST_MAIN would make: Main.qml's plots are Qt
// Charts, which draw through Graphics View.
int main(int argc, char** argv) {
    QApplication app(argc, argv);
    Setup setup;
    return quick_test_main_with_setup(argc, argv, "augmap_qml", nullptr, &setup);
}
#include "tst_qml_runner.moc"
