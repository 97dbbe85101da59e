#include <QSignalSpy>
#include <QtTest>

#include "edit_layer_model.h"

using namespace augmap;

class TstEditLayerModel : public QObject {
    Q_OBJECT
private slots:
    void strokeIsOneUndoStep() {
        EditLayerModel m;
        m.reset(0.05);
        m.setCell({1, 1}, 100);  // its own step
        m.beginStroke();
        for (int x = 0; x < 10; ++x) m.setCell({x, 5}, 100);
        m.setCell({1, 1}, -100);  // overwrite inside the stroke
        m.endStroke();
        QCOMPARE(m.count(), 11);
        m.undo();
        QCOMPARE(m.count(), 1);
        QCOMPARE(m.layer().get({1, 1}), std::int8_t(100));  // exact previous value restored
        m.undo();
        QCOMPARE(m.count(), 0);
        QVERIFY(!m.canUndo());
        m.redo();
        m.redo();
        QCOMPARE(m.count(), 11);
        QCOMPARE(m.layer().get({1, 1}), std::int8_t(-100));
        QVERIFY(!m.canRedo());
    }
    // Defect 7: keepout strokes share the edit layer's history, so Undo / Redo reach them.
    void sharedHistoryUndoesBothLayersInOrder() {
        EditLayerModel edits, keepout;
        keepout.shareHistoryWith(&edits);
        QSignalSpy editsChanged(&edits, &EditLayerModel::changed);
        edits.setCell({0, 0}, 100);
        keepout.beginStroke();
        keepout.setCell({1, 1}, 100);
        keepout.setCell({2, 1}, 100);
        keepout.endStroke();
        edits.setCell({3, 3}, -1);
        QVERIFY(edits.canUndo() && keepout.canUndo());
        QVERIFY(editsChanged.count() >= 3);  // the edit layer's canUndo binding follows keepout
        edits.undo();
        QCOMPARE(edits.layer().get({3, 3}), std::int8_t(0));
        QCOMPARE(keepout.count(), 2);
        edits.undo();  // the keepout stroke, from the edit layer's Undo
        QCOMPARE(keepout.count(), 0);
        QCOMPARE(edits.count(), 1);
        QVERIFY(edits.canRedo() && keepout.canRedo());
        edits.redo();
        QCOMPARE(keepout.count(), 2);
        keepout.undo();
        edits.undo();
        QCOMPARE(edits.count(), 0);
        QVERIFY(!edits.canUndo() && !keepout.canUndo());
        keepout.redo();
        QCOMPARE(edits.count(), 1);
        // A new map for the zone drops only its own steps.
        keepout.setCell({9, 9}, 100);
        keepout.reset(0.05);
        QVERIFY(edits.canUndo());
        edits.undo();
        QCOMPARE(edits.count(), 0);
        QVERIFY(!edits.canUndo());
    }
    void newEditClearsRedo() {
        EditLayerModel m;
        m.setCell({0, 0}, 100);
        m.undo();
        QVERIFY(m.canRedo());
        m.setCell({2, 2}, 100);
        QVERIFY(!m.canRedo());
    }
    void rejectsBadValues() {
        EditLayerModel m;
        QVERIFY_THROWS_EXCEPTION(EditError, m.setCell({0, 0}, 42));
        QCOMPARE(m.count(), 0);
        QVERIFY(!m.canUndo());
        QVERIFY_THROWS_EXCEPTION(EditError, m.applyChanges({{{0, 0}, 100}, {{1, 0}, 3}}));
        QCOMPARE(m.count(), 0);
    }
    void pendingChangesAreExact() {
        EditLayerModel m;
        m.setCell({0, 0}, 100);
        m.setCell({1, 0}, -100);
        auto first = m.takePendingChanges();
        QCOMPARE(first->size(), std::size_t(2));
        QCOMPARE(m.pendingCount(), 0);
        m.setCell({0, 0}, 0);  // removal is a change
        m.setCell({5, 5}, 100);
        m.setCell({5, 5}, 0);  // back to what was sent: no change
        auto second = m.takePendingChanges();
        QCOMPARE(second->size(), std::size_t(1));
        QCOMPARE(second->front(), (EditChange{{0, 0}, 0}));
        auto whole = m.takeSnapshot();
        QCOMPARE(whole->size(), std::size_t(1));
        QCOMPARE(whole->get({1, 0}), std::int8_t(-100));
    }
    void signalsChangedCells() {
        EditLayerModel m;
        QSignalSpy spy(&m, &EditLayerModel::cellsChanged);
        m.applyChanges({{{3, 4}, 100}, {{3, 5}, 100}});
        QCOMPARE(spy.count(), 1);
        m.undo();
        QCOMPARE(spy.count(), 2);
    }
    void clearAllIsUndoable() {
        EditLayerModel m;
        m.applyChanges({{{3, 4}, 100}, {{3, 5}, -100}});
        m.clearAll();
        QCOMPARE(m.count(), 0);
        m.undo();
        QCOMPARE(m.count(), 2);
        QCOMPARE(m.layer().get({3, 5}), std::int8_t(-100));
    }
    // Defect 8: "unsent" counts the cells that differ from what the merger was sent, so the
    // panel ("Edits N (M unsent)") and the Send button agree with the layer after any undo.
    void unsentCountsOnlyCellsThatDifferFromTheSent() {
        EditLayerModel m;
        m.reset(0.05);
        std::vector<EditChange> rect;
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 26; ++x) rect.push_back({{x, y}, 100});
        m.applyChanges(rect);  // 312 cells, never sent
        QCOMPARE(m.pendingCount(), 312);
        m.undo();
        QCOMPARE(m.count(), 0);
        QCOMPARE(m.pendingCount(), 0);  // nothing differs from what the merger has
        m.redo();
        QCOMPARE(m.pendingCount(), 312);
        QCOMPARE(m.takePendingChanges()->size(), std::size_t(312));
        QCOMPARE(m.pendingCount(), 0);
        QVERIFY(m.sentLayer() == m.layer());
        m.setCell({0, 0}, -100);  // a sent cell changed...
        QCOMPARE(m.pendingCount(), 1);
        m.undo();  // ...and back: the merger already has it
        QCOMPARE(m.pendingCount(), 0);
        QCOMPARE(m.takePendingChanges()->size(), std::size_t(0));
        m.undo();  // the whole rectangle, which was sent: 312 removals to send
        QCOMPARE(m.pendingCount(), 312);
    }
};

QTEST_GUILESS_MAIN(TstEditLayerModel)
#include "tst_edit_layer_model.moc"
