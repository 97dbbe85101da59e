#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>

#include <functional>
#include <memory>
#include <unordered_set>
#include <vector>

#include "map_snapshot.h"

namespace augmap {

// The operator's edit layer U on the UI thread, with undo / redo by stroke.
// A stroke (one press-drag-release, or one tool action) is one undo step; undo restores the
// exact previous value of every cell it touched.
class EditLayerModel : public QObject {
    Q_OBJECT
    QML_ELEMENT
    QML_UNCREATABLE("EditLayerModel is owned by SessionController")
    Q_PROPERTY(int count READ count NOTIFY changed)
    Q_PROPERTY(int pendingCount READ pendingCount NOTIFY changed)
    Q_PROPERTY(bool canUndo READ canUndo NOTIFY changed)
    Q_PROPERTY(bool canRedo READ canRedo NOTIFY changed)
    Q_PROPERTY(quint64 revision READ revision NOTIFY changed)

public:
    explicit EditLayerModel(QObject* parent = nullptr);
    ~EditLayerModel() override;

    // Joins `other`'s undo / redo history (the keepout zone with the edit layer): from then on
    // undo and redo on either model step back and forth through the strokes of both, in the
    // order they were made, and canUndo / canRedo are the same on both.
    void shareHistoryWith(EditLayerModel* other);

    const EditLayer& layer() const { return m_layer; }
    // Starts a new empty layer at `resolution` (a new map); clears history.
    void reset(double resolution);

    // Groups the following setCell calls into one undo step.
    void beginStroke();
    // Sets the edit of world cell w (0 removes); returns true if it changed. Outside a stroke
    // each call is its own undo step.
    bool setCell(const WorldCell& w, int value);
    void endStroke();
    // Applies a batch of changes as one undo step (tools that edit regions).
    int applyChanges(const std::vector<EditChange>& changes);

    // Records an operator action that is not a cell change (a loop closure added or removed)
    // as one undo step of this model's history, done already: undo calls apply(false), redo
    // apply(true). Like strokes, it drops the redo steps; reset() forgets it.
    void pushAction(std::function<void(bool redo)> apply);

    Q_INVOKABLE void undo();
    Q_INVOKABLE void redo();
    // Removes every edit (one undo step).
    Q_INVOKABLE void clearAll();

    int count() const { return static_cast<int>(m_layer.size()); }
    // Cells whose edit differs from what the merger was last sent (the one "unsent" count).
    int pendingCount() const { return static_cast<int>(m_unsent.size()); }
    bool canUndo() const { return !m_history->undo.empty(); }
    bool canRedo() const { return !m_history->redo.empty(); }
    // Increases with every change of the layer.
    quint64 revision() const { return m_revision; }

    // The layer as the merger was last sent it (the one owner of the "sent" state).
    const EditLayer& sentLayer() const { return m_sent; }
    // An immutable copy of the whole layer to send; marks everything as sent.
    EditLayerPtr takeSnapshot();
    // The changes since the last send (whole or incremental); marks them as sent.
    EditChangesPtr takePendingChanges();

signals:
    void changed();
    // Cells whose edit changed (for redrawing); emitted synchronously on the UI thread.
    void cellsChanged(const std::vector<augmap::WorldCell>& cells);

private:
    struct CellChange {
        WorldCell cell;
        std::int8_t before;
        std::int8_t after;
    };
    using Stroke = std::vector<CellChange>;
    // The undo / redo stacks, shared by the models of one history; each step names its model.
    struct Step {
        EditLayerModel* model;
        Stroke stroke;
        std::function<void(bool)> action;  // set for pushAction steps (no cells)
    };
    struct History {
        std::vector<Step> undo, redo;
        std::vector<EditLayerModel*> models;
    };
    void replay(const Stroke& s, bool forward);
    void finishChange(const std::vector<WorldCell>& cells);
    // Sets w in the layer and keeps m_unsent in step with it.
    void store(const WorldCell& w, int value);
    // Pushes a finished stroke of this model and drops the redo steps.
    void pushUndo(Stroke s);
    // Drops this model's steps from the history.
    void forgetSteps();
    // Emits changed() on every model of the history (their canUndo / canRedo follow).
    void historyChanged();

    EditLayer m_layer;
    EditLayer m_sent;
    std::unordered_set<WorldCell, WorldCellHash> m_unsent;  // cells where m_layer != m_sent
    std::shared_ptr<History> m_history;
    Stroke m_stroke;
    std::vector<WorldCell> m_stroke_cells;
    bool m_in_stroke = false;
    quint64 m_revision = 0;
};

}  // namespace augmap
