# Installed data and CPack packages (DEB, TGZ). See packaging/README.md for what goes where
# and why the QML modules are not installed as files.

# Scenarios: the apps find them exe-relative in <exe>/../share/augmap/scenarios.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenarios/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/augmap/scenarios
        FILES_MATCHING PATTERN "*.json")

if(AUGMAP_BUILD_APP)
    # Desktop integration of the GUI. The desktop file is named after
    # QGuiApplication::setDesktopFileName("augmap") in app/main.cpp.
    install(FILES augmap.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES io.github.augmap.augmap.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
    install(FILES icons/augmap.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

    # The 256 px PNG is rendered from the SVG at build time (librsvg2-bin, scripts/install-deps.sh).
    find_program(AUGMAP_RSVG_CONVERT rsvg-convert)
    if(AUGMAP_RSVG_CONVERT)
        set(icon_png ${CMAKE_CURRENT_BINARY_DIR}/icons/256x256/augmap.png)
        add_custom_command(OUTPUT ${icon_png}
            COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/256x256
            COMMAND ${AUGMAP_RSVG_CONVERT} --width 256 --height 256 --format png
                    --output ${icon_png} ${CMAKE_CURRENT_SOURCE_DIR}/icons/augmap.svg
            DEPENDS icons/augmap.svg
            COMMENT "Rendering the 256 px application icon"
            VERBATIM)
        add_custom_target(augmap_icon_png ALL DEPENDS ${icon_png})
        install(FILES ${icon_png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
    else()
        message(WARNING "rsvg-convert (Debian: librsvg2-bin) not found: the packages will have "
                        "the scalable icon only, and the packaging test will fail")
    endif()
endif()

# The licence: the Debian copyright file (machine-readable format) in the package's doc folder,
# LICENSE beside it in the tarball.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)

set(CPACK_PACKAGE_NAME augmap)
set(CPACK_PACKAGE_VENDOR "augmap developers")
set(CPACK_PACKAGE_CONTACT "augmap developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# The extended description (the DEB's synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY).
set(CPACK_PACKAGE_DESCRIPTION "augmap shows the occupancy grid a robot builds from LIDAR, odometry and
IMU with a Rao-Blackwellized particle filter while it maps, and lets an operator
correct it on a tile grid. The edits are merged back into the robot's map and
survive its later updates. Includes augmap-cli, a headless tool that maps
scenarios and CARMEN logs.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_STRIP_FILES ON)
# DEB: /usr. TGZ: relocatable bin/ and share/ under augmap-<version>-Linux/ (see CPackProjectConfig).
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/CPackProjectConfig.cmake)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# QML imports are not found by dpkg-shlibdeps: the Debian packages of the modules that
# qml/*.qml import (QtQuick, QtQuick.Controls, QtQuick.Layouts, QtQuick.Dialogs) and of the
# modules those import in turn (QtQuick.Window, QtQuick.Templates, QtQml.WorkerScript;
# QtQuick.Dialogs' non-native FileDialog imports Qt.labs.folderlistmodel). The packaging
# test checks that every system QML module the installed augmap reads belongs to one of these.
# The plots import QtCharts (qml6-module-qtcharts); the toolbar's SVG icons need Qt's SVG
# image plugin (libqt6svg6).
if(AUGMAP_BUILD_APP)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS
        "qml6-module-qtquick, qml6-module-qtquick-controls, qml6-module-qtquick-layouts, qml6-module-qtquick-dialogs, qml6-module-qtquick-window, qml6-module-qtquick-templates, qml6-module-qtqml-workerscript, qml6-module-qt-labs-folderlistmodel, qml6-module-qtcharts, libqt6svg6")
endif()
include(CPack)
