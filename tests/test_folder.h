// Files for tests: a fresh folder per test, named after the suite, the process and the
// test, removed after; and a file's whole content.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace rc::test {

inline std::filesystem::path freshTestFolder(const std::string& suite)
{
    const auto folder = std::filesystem::temp_directory_path() /
                        ("raycaster-" + suite + "-" + std::to_string(::getpid()) + "-" +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

// The bytes of the file at `path`; empty where it cannot be read.
inline std::string fileContent(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace rc::test
