#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace augmap::cli {

// A usage error: printed with the command's usage, exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Options of one sub-command: `--name value` pairs (repeatable ones keep every value) and flags.
class Args {
public:
    // Parses argv[first..]; `flags` take no value, every other `--name` takes one.
    Args(int argc, char** argv, int first, const std::vector<std::string>& known_values,
         const std::vector<std::string>& known_flags);
    bool has(const std::string& name) const { return m_values.count(name) || m_flags.count(name); }
    std::optional<std::string> value(const std::string& name) const;
    std::string required(const std::string& name) const;
    std::vector<std::string> all(const std::string& name) const;
    // Integer / floating values, with range checks. Throw UsageError naming the option.
    long long integer(const std::string& name, long long fallback, long long lo,
                      long long hi) const;
    double number(const std::string& name, double fallback) const;

private:
    std::multimap<std::string, std::string> m_values;
    std::multimap<std::string, bool> m_flags;
};

}  // namespace augmap::cli
