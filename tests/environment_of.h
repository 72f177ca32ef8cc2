// A made-up process environment, for the functions that read variables through an
// EnvironmentLookup.
#pragma once

#include "host/opencl/pocl_cache.h"

#include <map>
#include <string>

namespace rc::test {

// An environment holding only `variables`.
inline EnvironmentLookup environmentOf(std::map<std::string, std::string> variables)
{
    return [variables = std::move(variables)](const char* name) -> const char* {
        const auto found = variables.find(name);
        return found == variables.end() ? nullptr : found->second.c_str();
    };
}

} // namespace rc::test
