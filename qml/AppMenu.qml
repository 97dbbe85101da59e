import QtQuick
import QtQuick.Controls

// A menu as wide as its widest item (the Basic style's fixed 200 px cut items off), whose
// items show their action's shortcut on the right.
Menu {
    id: menu
    width: {
        let w = 0;
        for (let i = 0; i < count; ++i) {
            const item = itemAt(i);
            if (item) w = Math.max(w, item.implicitWidth);
        }
        return Math.max(160, w + leftPadding + rightPadding);
    }
    delegate: AppMenuItem {}
}
