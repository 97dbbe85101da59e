#include "cli_args.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace augmap::cli {

Args::Args(int argc, char** argv, int first, const std::vector<std::string>& known_values,
           const std::vector<std::string>& known_flags) {
    for (int i = first; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
        std::string name = a.substr(2), val;
        const auto eq = name.find('=');
        bool inline_value = false;
        if (eq != std::string::npos) {
            val = name.substr(eq + 1);
            name = name.substr(0, eq);
            inline_value = true;
        }
        if (std::find(known_flags.begin(), known_flags.end(), name) != known_flags.end()) {
            if (inline_value) throw UsageError("--" + name + " takes no value");
            m_flags.emplace(name, true);
            continue;
        }
        if (std::find(known_values.begin(), known_values.end(), name) == known_values.end())
            throw UsageError("unknown option --" + name);
        if (!inline_value) {
            if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
            val = argv[++i];
        }
        m_values.emplace(name, val);
    }
}

std::optional<std::string> Args::value(const std::string& name) const {
    auto range = m_values.equal_range(name);
    if (range.first == range.second) return std::nullopt;
    if (std::next(range.first) != range.second) throw UsageError("--" + name + " given twice");
    return range.first->second;
}

std::string Args::required(const std::string& name) const {
    auto v = value(name);
    if (!v) throw UsageError("missing --" + name);
    return *v;
}

std::vector<std::string> Args::all(const std::string& name) const {
    std::vector<std::string> out;
    auto range = m_values.equal_range(name);
    for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
    return out;
}

long long Args::integer(const std::string& name, long long fallback, long long lo,
                        long long hi) const {
    auto v = value(name);
    if (!v) return fallback;
    long long out = 0;
    const auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (ec != std::errc() || p != v->data() + v->size())
        throw UsageError("--" + name + " must be an integer, got '" + *v + "'");
    if (out < lo || out > hi)
        throw UsageError("--" + name + " must be in " + std::to_string(lo) + ".." +
                         std::to_string(hi));
    return out;
}

double Args::number(const std::string& name, double fallback) const {
    auto v = value(name);
    if (!v) return fallback;
    try {
        std::size_t used = 0;
        const double d = std::stod(*v, &used);
        if (used != v->size() || !std::isfinite(d)) throw std::invalid_argument("");
        return d;
    } catch (const std::exception&) {
        throw UsageError("--" + name + " must be a number, got '" + *v + "'");
    }
}

}  // namespace augmap::cli
