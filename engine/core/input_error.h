#pragma once

#include <stdexcept>
#include <string>

namespace augmap {

// The one base class for "this input is bad": a file (or stream) that cannot be used, with where
// the problem is. what() reads "<file>:<line>: <field>: <detail>"; the line is left out when 0
// and the field when empty or when the detail starts with it, e.g. "edits.json: /actions/2/radius:
// must be >= 0" or "map.yaml:3: origin must have 3 values [x, y, yaw]". Catch InputError to report
// any bad input (IoError, EditScriptError, ScenarioError, CarmenError all derive from it).
class InputError : public std::runtime_error {
public:
    // line is 1-based (0: no line); field names the value inside the file (empty: none).
    InputError(std::string file, std::string detail, int line = 0, std::string field = {});

    const std::string& file() const { return m_file; }
    int line() const { return m_line; }
    const std::string& field() const { return m_field; }
    // The message without the "<file>:<line>: <field>: " prefix.
    const std::string& detail() const { return m_detail; }

private:
    std::string m_file;
    std::string m_detail;
    std::string m_field;
    int m_line;
};

}  // namespace augmap
