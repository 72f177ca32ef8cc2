// Parsing JSON the way scene files need it: in linear time, refusing nesting deeper than
// kMaxNesting and any object that repeats a key, before the document is used.
#pragma once

#include "host/scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rc {

// A scene is 4 levels deep (document, camera, viewport, corner array). Messages dump
// values recursively, so a few MB of "[[[[..." would overflow the stack: such nesting is
// refused while parsing.
inline constexpr int kMaxNesting = 64;

// Parses `text` (the content of `origin`). Throws UsageError for nesting deeper than
// kMaxNesting or a repeated key (naming its JSON path); nlohmann's parse_error or
// out_of_range for malformed JSON or a number beyond double's range.
nlohmann::json parseStrictJson(const std::string& text, const std::string& origin);

// The numbers of `text`, a document parseStrictJson accepts, whose literal is not zero but
// whose double is (1e-400), by JSON path. Read again only to explain a refusal.
UnderflowedLiterals underflowedLiterals(const std::string& text);

} // namespace rc
