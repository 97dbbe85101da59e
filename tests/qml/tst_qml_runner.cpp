// Qt Quick Test runner for augmap's QML tests: adds the static modules and their import path.
#include <QtQml/qqmlextensionplugin.h>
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

QUICK_TEST_MAIN_WITH_SETUP(augmap_qml, Setup)
#include "tst_qml_runner.moc"
