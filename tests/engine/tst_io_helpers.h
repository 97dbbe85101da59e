#pragma once

// Helpers shared by the engine/io tests (tst_io_atomic, tst_grid_json, tst_map_yaml,
// tst_session, tst_session_journal).

#include <QtTest>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "io/io_error.h"

namespace augmap::test {

// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// Replaces a file's content (plain, non-atomic write for setting up fixtures).
inline void put(const std::filesystem::path& p, const std::string& s) {
    std::ofstream(p, std::ios::binary) << s;
}

// The names in a folder.
inline std::set<std::string> entries(const std::filesystem::path& dir) {
    std::set<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        out.insert(e.path().filename().string());
    return out;
}

// The what() of the IoError f() throws, or "" if it throws none.
template <class F>
std::string ioErrorOf(F&& f) {
    try {
        f();
    } catch (const IoError& e) {
        return e.what();
    }
    return {};
}

}  // namespace augmap::test

// Fails the current test unless `text` contains `needle`.
#define AUGMAP_VERIFY_CONTAINS(text, needle)                      \
    QVERIFY2(std::string(text).find(needle) != std::string::npos, \
             ("expected '" + std::string(needle) + "' in '" + std::string(text) + "'").c_str())

// Fails unless `expr` throws an IoError whose message starts with `prefix` and contains `needle`.
#define AUGMAP_VERIFY_IO_ERROR(expr, prefix, needle)                                     \
    do {                                                                                 \
        const std::string err_ = ::augmap::test::ioErrorOf([&] { (void)(expr); });       \
        QVERIFY2(err_.rfind(prefix, 0) == 0,                                             \
                 ("'" + err_ + "' does not start with " + std::string(prefix)).c_str()); \
        AUGMAP_VERIFY_CONTAINS(err_, needle);                                            \
    } while (0)
