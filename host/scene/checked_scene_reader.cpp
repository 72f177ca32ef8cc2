#include "host/scene/checked_scene_reader.h"

#include "host/errors.h"
#include "host/message_text.h"
#include "host/scene/scene_schema.h"
#include "host/scene/strict_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace rc {

namespace {

using Json = nlohmann::json;

constexpr std::size_t kVectorLength = 3;

// "an object", "an array", "a string", "a number", "a boolean", "null"
std::string typeName(const Json& j)
{
    const std::string t = j.type_name();
    if (j.is_null())
        return t;
    return (t == "object" || t == "array" ? "an " : "a ") + t;
}

// Shows a value the way the user wrote it, escaped (non-ASCII too) and shortened if long.
std::string shown(const Json& j)
{
    if (j.is_string())
        return quotedEscaped(j.get_ref<const std::string&>());
    constexpr int kCompact = -1;
    constexpr bool kEnsureAscii = true;
    return shortened(j.dump(kCompact, ' ', kEnsureAscii));
}

// A JSON value together with where it is, so every complaint can say so: the Node of
// host/scene/scene_schema.h.
class Node {
public:
    Node(const Json& value, std::string path, const std::string& origin)
        : value_(value), path_(std::move(path)), origin_(origin)
    {
    }

    [[noreturn]] void fail(const std::string& problem) const
    {
        throw UsageError(origin_ + ": " + (path_.empty() ? "the document" : path_) + " " + problem);
    }

    Node member(std::string_view key) const
    {
        const Json& obj = object();
        auto it = obj.find(key);
        if (it == obj.end())
            fail("has no \"" + std::string(key) + "\"; it is required");
        return child(*it, key);
    }

    std::optional<Node> optionalMember(std::string_view key) const
    {
        const Json& obj = object();
        auto it = obj.find(key);
        if (it == obj.end())
            return std::nullopt;
        return child(*it, key);
    }

    // Every key of this object must be one of `allowed` (the parse refused repeated keys).
    void onlyKeys(KeyList allowed) const
    {
        for (const auto& [key, v] : object().items()) {
            if (std::find(allowed.begin(), allowed.end(), key) != allowed.end())
                continue;
            std::vector<std::string> sorted(allowed.begin(), allowed.end());
            std::sort(sorted.begin(), sorted.end());
            std::string list;
            for (const auto& a : sorted)
                list += (list.empty() ? "" : ", ") + a;
            fail("has unknown key " + quotedEscaped(key) + "; allowed keys: " + list);
        }
    }

    double number() const
    {
        if (!value_.is_number())
            fail("is " + typeName(value_) + " (" + shown(value_) + "); allowed: a number");
        const double v = value_.get<double>();
        if (!std::isfinite(v))
            fail("is " + shown(value_) + "; allowed: a finite number");
        return v;
    }

    int integer(int low, int high) const
    {
        if (!value_.is_number_integer())
            fail("is " + shown(value_) + "; allowed: an integer in [" + std::to_string(low) + ", " +
                 std::to_string(high) + "]");
        // get<long long>() of a uint64 above INT64_MAX would wrap to a negative number
        // and name the wrong value in the message, so each representation is compared as it is.
        const bool in_range = value_.is_number_unsigned()
                                  ? schema::inIntRange(value_.get<std::uint64_t>(), low, high)
                                  : schema::inIntRange(value_.get<std::int64_t>(), low, high);
        if (!in_range)
            fail("is " + shown(value_) + "; allowed: an integer in [" + std::to_string(low) + ", " +
                 std::to_string(high) + "]");
        return int(value_.get<std::int64_t>());
    }

    std::string text() const
    {
        if (!value_.is_string())
            fail("is " + typeName(value_) + " (" + shown(value_) + "); allowed: a string");
        return value_.get<std::string>();
    }

    bool boolean() const
    {
        if (!value_.is_boolean())
            fail("is " + typeName(value_) + " (" + shown(value_) + "); allowed: true or false");
        return value_.get<bool>();
    }

    Vec3 vector() const
    {
        if (!value_.is_array() || value_.size() != kVectorLength)
            fail("is " + shown(value_) + "; allowed: an array of 3 numbers");
        return {element(0).number(), element(1).number(), element(2).number()};
    }

    template <class Visit> void forEachElement(Visit visit) const
    {
        if (!value_.is_array())
            fail("is " + typeName(value_) + "; allowed: an array");
        for (std::size_t i = 0; i < value_.size(); ++i)
            visit(element(i));
    }

private:
    const Json& object() const
    {
        if (!value_.is_object())
            fail("is " + typeName(value_) + " (" + shown(value_) + "); allowed: an object");
        return value_;
    }

    Node element(std::size_t i) const
    {
        return Node(value_.at(i), path_ + "[" + std::to_string(i) + "]", origin_);
    }

    Node child(const Json& v, std::string_view key) const
    {
        return Node(v, path_.empty() ? std::string(key) : path_ + "." + std::string(key), origin_);
    }

    const Json& value_;
    std::string path_;
    const std::string& origin_;
};

// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." without the tag.
std::string plainParseMessage(const std::string& what)
{
    const auto close = what.find("] ");
    return close == std::string::npos ? what : what.substr(close + 2);
}

Json parseDocument(const std::string& text, const std::string& origin)
{
    try {
        return parseStrictJson(text, origin);
    } catch (const Json::parse_error& e) {
        throw UsageError(origin + ": not valid JSON: " + plainParseMessage(e.what()));
    } catch (const Json::out_of_range& e) { // a number beyond double's range
        throw UsageError(origin + ": " + plainParseMessage(e.what()) + "; allowed: finite numbers");
    }
}

} // namespace

SceneFile readSceneChecked(const std::string& text, const std::string& origin)
{
    const Json doc = parseDocument(text, origin);
    return schema::readDocument(Node(doc, "", origin));
}

Camera readCameraChecked(const std::string& text, const std::string& origin)
{
    const Json doc = parseDocument(text, origin);
    return schema::readCamera(Node(doc, "camera", origin));
}

} // namespace rc
