# Installed data and CPack packages (DEB, TGZ).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenarios/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/augmap/scenarios
        FILES_MATCHING PATTERN "*.json")

set(CPACK_PACKAGE_NAME augmap)
set(CPACK_PACKAGE_VENDOR "augmap developers")
set(CPACK_PACKAGE_CONTACT "augmap developers <augmap@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# QML imports are not found by dpkg-shlibdeps: list the modules Main.qml imports.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "qml6-module-qtquick, qml6-module-qtquick-controls, qml6-module-qtquick-layouts, qml6-module-qtquick-window, qml6-module-qtquick-templates, qml6-module-qtquick-dialogs, qml6-module-qtqml-workerscript")
include(CPack)
