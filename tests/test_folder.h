// A fresh folder per test, named after the suite, the process and the test, removed after.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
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

} // namespace rc::test
