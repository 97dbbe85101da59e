import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Qt.labs.folderlistmodel

// A save dialog: a path field (type a name or a whole path), the folder's files to pick from
// or to navigate, Save (Enter) and Cancel, and a question before an existing file is replaced.
// Qt 6.4's QtQuick.Dialogs FileDialog in SaveFile mode reads "Open", stays disabled after a
// name is typed and ignores Enter; this one does what a save dialog does.
Dialog {
    id: dialog
    objectName: "saveFileDialog"
    // The folder shown first and the name suggested.
    property string folder: ""
    property string suggestedName: ""
    // Appended when the typed name has no extension.
    property string defaultSuffix: ""
    property string filterLabel: ""
    property string acceptText: qsTr("Save")
    // The chosen file (a local path) once accepted.
    property string selectedPath: ""
    signal fileChosen(string path)

    modal: true
    anchors.centerIn: Overlay.overlay
    width: Math.min(640, parent ? parent.width - 40 : 640)
    height: Math.min(480, parent ? parent.height - 40 : 480)
    padding: 12

    function openIn(dir, name) {
        if (dir.length > 0) folder = dir;
        suggestedName = name;
        pathField.text = (folder.length > 0 ? folder.replace(/\/$/, "") + "/" : "") + name;
        open();
        pathField.forceActiveFocus();
        const dot = pathField.text.lastIndexOf(".");
        const slash = pathField.text.lastIndexOf("/");
        pathField.select(slash + 1, dot > slash ? dot : pathField.text.length);
    }
    // The path the field names, with the default suffix when the name has none.
    function resolvedPath() {
        let p = pathField.text.trim();
        if (p.startsWith("file://")) p = decodeURIComponent(p.substring(7));
        if (!p.startsWith("/") && folder.length > 0) p = folder.replace(/\/$/, "") + "/" + p;
        const name = p.substring(p.lastIndexOf("/") + 1);
        if (defaultSuffix.length > 0 && name.indexOf(".") < 0) p += "." + defaultSuffix;
        return p;
    }
    function existsInListing(path) {
        const dir = path.substring(0, path.lastIndexOf("/"));
        if (dir !== folder.replace(/\/$/, "")) return false;
        const files = listingLoader.item ? listingLoader.item.files : null;
        return files !== null && files.indexOf("file://" + path) >= 0;
    }
    function trySave() {
        if (!saveButton.enabled) return;
        const p = resolvedPath();
        if (existsInListing(p) && !replaceDialog.visible) {
            replaceDialog.path = p;
            replaceDialog.open();
            return;
        }
        finish(p);
    }
    function finish(p) {
        selectedPath = p;
        folder = p.substring(0, p.lastIndexOf("/"));
        close();
        fileChosen(p);
    }

    contentItem: ColumnLayout {
        spacing: 8
        RowLayout {
            Layout.fillWidth: true
            ToolButton {
                objectName: "upButton"
                text: "\u2191"
                enabled: dialog.folder.length > 1
                ToolTip.visible: hovered
                ToolTip.text: qsTr("Parent folder")
                onClicked: {
                    const up = dialog.folder.replace(/\/$/, "");
                    dialog.folder = up.substring(0, up.lastIndexOf("/")) || "/";
                }
            }
            Label {
                Layout.fillWidth: true
                text: dialog.folder
                elide: Text.ElideLeft
            }
        }
        Frame {
            Layout.fillWidth: true
            Layout.fillHeight: true
            padding: 1
            // Made while the dialog is open only: no folder scanning thread before.
            Loader {
                id: listingLoader
                anchors.fill: parent
                active: dialog.visible
                sourceComponent: ListView {
                    readonly property alias files: files
                    clip: true
                    model: FolderListModel {
                        id: files
                        folder: dialog.folder.length > 0 ? "file://" + dialog.folder : ""
                        showDirsFirst: true
                        showDotAndDotDot: false
                        nameFilters: dialog.defaultSuffix.length > 0 ? ["*." + dialog.defaultSuffix] : ["*"]
                    }
                    ScrollBar.vertical: ScrollBar {}
                    delegate: ItemDelegate {
                        required property string fileName
                        required property string filePath
                        required property bool fileIsDir
                        width: ListView.view.width
                        text: fileIsDir ? fileName + "/" : fileName
                        font.bold: fileIsDir
                        onClicked: {
                            if (fileIsDir) dialog.folder = filePath;
                            else pathField.text = filePath;
                        }
                        onDoubleClicked: if (!fileIsDir) { pathField.text = filePath; dialog.trySave(); }
                    }
                }
            }
        }
        RowLayout {
            Layout.fillWidth: true
            Label { text: qsTr("Save as") }
            TextField {
                id: pathField
                objectName: "pathField"
                Layout.fillWidth: true
                selectByMouse: true
                placeholderText: qsTr("File name or full path")
                onAccepted: dialog.trySave()
                Keys.onEscapePressed: dialog.reject()
            }
        }
        RowLayout {
            Layout.fillWidth: true
            Label {
                Layout.fillWidth: true
                text: dialog.filterLabel
                opacity: 0.7
                elide: Text.ElideRight
            }
            Button {
                objectName: "cancelButton"
                text: qsTr("Cancel")
                onClicked: dialog.reject()
            }
            Button {
                id: saveButton
                objectName: "saveButton"
                text: dialog.acceptText
                highlighted: true
                enabled: {
                    const t = pathField.text.trim();
                    return t.length > 0 && !t.endsWith("/");
                }
                onClicked: dialog.trySave()
            }
        }
    }

    Dialog {
        id: replaceDialog
        objectName: "replaceDialog"
        property string path: ""
        title: qsTr("Replace the file?")
        modal: true
        anchors.centerIn: parent
        standardButtons: Dialog.Yes | Dialog.No
        Label { text: qsTr("%1 already exists. Replace it?").arg(replaceDialog.path) }
        onAccepted: dialog.finish(path)
    }
}
