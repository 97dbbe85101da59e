#include "run_status.h"

namespace augmap {

namespace {
constexpr std::size_t kMaxSamples = 20000;  // a long log: the oldest half is thinned out
}

RunStatus::RunStatus(QObject* parent) : QObject(parent) {}

void RunStatus::clear() {
    m_latest.reset();
    m_history.clear();
    emit changed();
}

void RunStatus::update(MapSnapshotPtr s) {
    const bool new_scans =
        s && (!m_latest || s->scans_processed != m_latest->scans_processed || m_history.empty());
    m_latest = std::move(s);
    if (new_scans && m_latest->scans_processed > 0) {
        if (m_history.size() >= kMaxSamples) {  // keep every other one of the older half
            std::vector<Sample> thinned;
            for (std::size_t i = 0; i < m_history.size(); ++i)
                if (i >= m_history.size() / 2 || i % 2 == 0) thinned.push_back(m_history[i]);
            m_history = std::move(thinned);
        }
        m_history.push_back({runTime(), neff(), matchScore(), f1(), resamples(), hasAccuracy()});
        emit changed();
        emit sampled();
        return;
    }
    emit changed();
}

QVariantList RunStatus::series(const QString& name, int from) const {
    QVariantList out;
    const std::size_t first = static_cast<std::size_t>(std::max(0, from));
    for (std::size_t i = first; i < m_history.size(); ++i) {
        const Sample& s = m_history[i];
        if (name == QLatin1String("neff")) {
            out.append(QPointF(s.t, s.neff));
        } else if (name == QLatin1String("matchScore")) {
            out.append(QPointF(s.t, s.match));
        } else if (name == QLatin1String("f1")) {
            if (s.has_f1) out.append(QPointF(s.t, s.f1));
        } else if (name == QLatin1String("resamples")) {
            const int before = i > 0 ? m_history[i - 1].resamples : 0;
            if (s.resamples > before) out.append(QPointF(s.t, s.resamples));
        }
    }
    return out;
}

}  // namespace augmap
