#include "host/scene/fast_scene_reader.h"

#include "host/scene/scene_schema.h"

#include <simdjson.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace rc {

namespace {

using simdjson::dom::element;
using simdjson::dom::element_type;

// Thrown by FastNode::fail: the file is left to the checked reader, which says why.
struct Refused {};

constexpr std::size_t kVectorLength = 3;
constexpr std::size_t kMostKeys = 6; // the longest KeyList of the schema

// A simdjson value: the Node of host/scene/scene_schema.h, with no messages.
class FastNode {
public:
    explicit FastNode(element value) : value_(value) {}

    [[noreturn]] void fail(const std::string&) const { throw Refused{}; }

    FastNode member(std::string_view key) const
    {
        element v;
        if (object().at_key(key).get(v) != simdjson::SUCCESS)
            fail({});
        return FastNode(v);
    }

    std::optional<FastNode> optionalMember(std::string_view key) const
    {
        element v;
        if (object().at_key(key).get(v) != simdjson::SUCCESS)
            return std::nullopt;
        return FastNode(v);
    }

    // simdjson keeps a repeated key, so each allowed key is also counted here.
    void onlyKeys(KeyList allowed) const
    {
        if (allowed.size() > kMostKeys)
            fail({});
        std::array<bool, kMostKeys> seen{};
        for (const auto field : object()) {
            const auto at = std::find(allowed.begin(), allowed.end(), field.key);
            if (at == allowed.end())
                fail({});
            bool& once = seen[std::size_t(at - allowed.begin())];
            if (once)
                fail({});
            once = true;
        }
    }

    double number() const
    {
        double v = 0;
        if (value_.get_double().get(v) != simdjson::SUCCESS || !std::isfinite(v))
            fail({});
        return v;
    }

    int integer(int low, int high) const
    {
        if (value_.type() == element_type::INT64) {
            const std::int64_t v = value_.get_int64().value_unsafe();
            if (schema::inIntRange(v, low, high))
                return int(v);
        } else if (value_.type() == element_type::UINT64) {
            const std::uint64_t v = value_.get_uint64().value_unsafe();
            if (schema::inIntRange(v, low, high))
                return int(v);
        }
        fail({});
    }

    std::string text() const
    {
        std::string_view s;
        if (value_.get_string().get(s) != simdjson::SUCCESS)
            fail({});
        return std::string(s);
    }

    bool boolean() const
    {
        bool b = false;
        if (value_.get_bool().get(b) != simdjson::SUCCESS)
            fail({});
        return b;
    }

    Vec3 vector() const
    {
        std::array<double, kVectorLength> xyz{};
        std::size_t n = 0;
        for (const element e : array()) {
            if (n == kVectorLength)
                fail({});
            xyz[n++] = FastNode(e).number();
        }
        if (n != kVectorLength)
            fail({});
        return {xyz[0], xyz[1], xyz[2]};
    }

    template <class Visit> void forEachElement(Visit visit) const
    {
        for (const element e : array())
            visit(FastNode(e));
    }

private:
    simdjson::dom::object object() const
    {
        simdjson::dom::object o;
        if (value_.get_object().get(o) != simdjson::SUCCESS)
            fail({});
        return o;
    }

    simdjson::dom::array array() const
    {
        simdjson::dom::array a;
        if (value_.get_array().get(a) != simdjson::SUCCESS)
            fail({});
        return a;
    }

    element value_;
};

} // namespace

std::optional<SceneFile> readSceneFast(const std::string& text)
{
    simdjson::dom::parser parser;
    const simdjson::padded_string padded(text);
    element root;
    if (parser.parse(padded).get(root) != simdjson::SUCCESS)
        return std::nullopt;
    try {
        return schema::readDocument(FastNode(root));
    } catch (const Refused&) {
        return std::nullopt;
    }
}

} // namespace rc
