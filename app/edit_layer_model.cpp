#include "edit_layer_model.h"

#include <algorithm>

namespace augmap {

namespace {
template <class Steps, class Model>
void eraseStepsOf(Steps& steps, Model* m) {
    steps.erase(
        std::remove_if(steps.begin(), steps.end(), [m](const auto& s) { return s.model == m; }),
        steps.end());
}
}  // namespace

EditLayerModel::EditLayerModel(QObject* parent)
    : QObject(parent), m_history(std::make_shared<History>()) {
    m_history->models.push_back(this);
}

EditLayerModel::~EditLayerModel() {
    forgetSteps();
    auto& models = m_history->models;
    models.erase(std::remove(models.begin(), models.end(), this), models.end());
}

void EditLayerModel::shareHistoryWith(EditLayerModel* other) {
    if (!other || other->m_history == m_history) return;
    endStroke();
    forgetSteps();  // a fresh start: steps of two histories have no common order
    auto& models = m_history->models;
    models.erase(std::remove(models.begin(), models.end(), this), models.end());
    m_history = other->m_history;
    m_history->models.push_back(this);
    historyChanged();
}

void EditLayerModel::forgetSteps() {
    eraseStepsOf(m_history->undo, this);
    eraseStepsOf(m_history->redo, this);
}

void EditLayerModel::pushUndo(Stroke s) {
    m_history->undo.push_back({this, std::move(s), {}});
    m_history->redo.clear();
}

void EditLayerModel::pushAction(std::function<void(bool)> apply) {
    for (EditLayerModel* m : m_history->models) m->endStroke();
    m_history->undo.push_back({this, {}, std::move(apply)});
    m_history->redo.clear();
    historyChanged();
}

void EditLayerModel::historyChanged() {
    for (EditLayerModel* m : m_history->models)
        if (m != this) emit m->changed();
    emit changed();
}

void EditLayerModel::reset(double resolution) {
    std::vector<WorldCell> cells;
    for (const auto& [w, v] : m_layer.cells()) cells.push_back(w);
    m_layer = EditLayer(resolution);
    m_sent = EditLayer(resolution);
    m_unsent.clear();
    forgetSteps();
    m_stroke.clear();
    m_in_stroke = false;
    finishChange(cells);
}

void EditLayerModel::beginStroke() {
    if (m_in_stroke) endStroke();
    m_in_stroke = true;
    m_stroke.clear();
}

bool EditLayerModel::setCell(const WorldCell& w, int value) {
    const std::int8_t before = m_layer.get(w);
    if (before == value) return false;
    store(w, value);  // throws EditError on a bad value, before anything changed
    const CellChange c{w, before, static_cast<std::int8_t>(value)};
    if (m_in_stroke) {
        m_stroke.push_back(c);
        ++m_revision;
        emit cellsChanged({w});
        emit changed();
    } else {
        pushUndo({c});
        finishChange({w});
    }
    return true;
}

void EditLayerModel::endStroke() {
    if (!m_in_stroke) return;
    m_in_stroke = false;
    if (m_stroke.empty()) return;
    pushUndo(std::move(m_stroke));
    m_stroke.clear();
    historyChanged();
}

int EditLayerModel::applyChanges(const std::vector<EditChange>& changes) {
    for (const auto& c : changes)
        if (!isValidEdit(c.value))
            throw EditError("edit value is not one of " + std::string(kEditValuesText));
    Stroke s;
    std::vector<WorldCell> cells;
    for (const auto& c : changes) {
        const std::int8_t before = m_layer.get(c.cell);
        if (before == c.value) continue;
        store(c.cell, c.value);
        s.push_back({c.cell, before, c.value});
        cells.push_back(c.cell);
    }
    if (s.empty()) return 0;
    const int n = static_cast<int>(s.size());
    pushUndo(std::move(s));
    finishChange(cells);
    return n;
}

void EditLayerModel::replay(const Stroke& s, bool forward) {
    std::vector<WorldCell> cells;
    cells.reserve(s.size());
    if (forward) {
        for (const auto& c : s) {
            store(c.cell, c.after);
            cells.push_back(c.cell);
        }
    } else {
        for (auto it = s.rbegin(); it != s.rend(); ++it) {
            store(it->cell, it->before);
            cells.push_back(it->cell);
        }
    }
    finishChange(cells);
}

void EditLayerModel::undo() {
    for (EditLayerModel* m : m_history->models) m->endStroke();
    if (m_history->undo.empty()) return;
    Step s = std::move(m_history->undo.back());
    m_history->undo.pop_back();
    if (s.action)
        s.action(false);
    else
        s.model->replay(s.stroke, false);
    m_history->redo.push_back(std::move(s));
    historyChanged();
}

void EditLayerModel::redo() {
    for (EditLayerModel* m : m_history->models) m->endStroke();
    if (m_history->redo.empty()) return;
    Step s = std::move(m_history->redo.back());
    m_history->redo.pop_back();
    if (s.action)
        s.action(true);
    else
        s.model->replay(s.stroke, true);
    m_history->undo.push_back(std::move(s));
    historyChanged();
}

void EditLayerModel::clearAll() {
    std::vector<EditChange> changes;
    for (const auto& [w, v] : m_layer.cells()) changes.push_back({w, kEditNone});
    applyChanges(changes);
}

void EditLayerModel::store(const WorldCell& w, int value) {
    m_layer.set(w, value);
    if (m_sent.get(w) == value)
        m_unsent.erase(w);
    else
        m_unsent.insert(w);
}

void EditLayerModel::finishChange(const std::vector<WorldCell>& cells) {
    ++m_revision;
    if (!cells.empty()) emit cellsChanged(cells);
    historyChanged();
}

EditLayerPtr EditLayerModel::takeSnapshot() {
    m_sent = m_layer;
    m_unsent.clear();
    emit changed();
    return std::make_shared<const EditLayer>(m_layer);
}

EditChangesPtr EditLayerModel::takePendingChanges() {
    auto out = std::make_shared<std::vector<EditChange>>();
    out->reserve(m_unsent.size());
    for (const WorldCell& w : m_unsent) {
        const std::int8_t v = m_layer.get(w);
        out->push_back({w, v});
        m_sent.set(w, v);
    }
    m_unsent.clear();
    emit changed();
    return out;
}

}  // namespace augmap
