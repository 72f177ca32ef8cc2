#include "host/scene/strict_json.h"

#include "host/errors.h"
#include "host/message_text.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <utility>
#include <vector>

namespace rc {

namespace {

using Json = nlohmann::json;

// nlohmann's SAX events, building the document as the DOM parser does (each value is
// appended once, so the parse is linear), with the two extra refusals.
class StrictBuilder {
public:
    // Records in `underflowed`, if given, each number whose literal underflows to 0.
    StrictBuilder(Json& root, UnderflowedLiterals* underflowed)
        : root_(root), underflowed_(underflowed)
    {
    }

    bool null() { return add(nullptr); }
    bool boolean(bool b) { return add(b); }
    bool number_integer(Json::number_integer_t n) { return add(n); }
    bool number_unsigned(Json::number_unsigned_t n) { return add(n); }
    bool number_float(Json::number_float_t x, const std::string& literal)
    {
        if (underflowed_ && x == 0 && hasNonZeroDigit(literal))
            (*underflowed_)[pathOfNext()] = literal;
        return add(x);
    }
    bool string(std::string& s) { return add(std::move(s)); }
    bool binary(Json::binary_t& b) { return add(std::move(b)); }

    bool start_object(std::size_t) { return open(Json::object()); }
    bool start_array(std::size_t) { return open(Json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(std::string& k)
    {
        Level& level = open_.back();
        if (level.value->contains(k)) {
            refusal_ = pathOf(open_.size()) + " has the key " + quotedEscaped(k) +
                       " twice; allowed: each key once";
            return false;
        }
        level.key = std::move(k);
        return true;
    }

    template <class Exception> bool parse_error(std::size_t, const std::string&, const Exception& e)
    {
        throw e;
    }

    // Why the parse was stopped, if it was.
    const std::optional<std::string>& refusal() const { return refusal_; }

private:
    struct Level {
        Json* value;
        std::string segment; // ".key" or "[i]": where it sits in its parent
        std::string key;     // an object's key awaiting its value
    };

    // Where the next value goes: appended to the open array, or under the pending key.
    Json* slotForNext()
    {
        if (open_.empty())
            return &root_;
        Level& parent = open_.back();
        if (parent.value->is_array()) {
            parent.value->push_back(nullptr);
            return &parent.value->back();
        }
        return &(*parent.value)[parent.key];
    }

    // The path segment that names the next value in its parent: "[3]" or ".radius".
    std::string segmentForNext() const
    {
        if (open_.empty())
            return "";
        const Level& parent = open_.back();
        if (parent.value->is_array())
            return "[" + std::to_string(parent.value->size()) + "]";
        return keySegment(parent.key);
    }

    // A literal's significand, before any exponent, has a digit 1 to 9: "1e-400", not "0e5".
    static bool hasNonZeroDigit(const std::string& literal)
    {
        const auto exponent = literal.find_first_of("eE");
        const auto significand = literal.substr(0, exponent);
        return significand.find_first_of("123456789") != std::string::npos;
    }

    // The JSON path of the value about to be added: "spheres[0].radius".
    std::string pathOfNext() const
    {
        std::string path;
        for (std::size_t i = 1; i < open_.size(); ++i)
            path += open_[i].segment;
        path += segmentForNext();
        return !path.empty() && path.front() == '.' ? path.substr(1) : path;
    }

    // ".radius", or ["odd key"] for a key that is not a plain word
    static std::string keySegment(const std::string& key)
    {
        const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
        });
        return plain ? "." + key : "[" + quotedEscaped(key) + "]";
    }

    template <class Value> bool add(Value&& v)
    {
        *slotForNext() = std::forward<Value>(v);
        return true;
    }

    bool open(Json&& container)
    {
        if (open_.size() >= std::size_t(kMaxNesting)) {
            refusal_ = "nests arrays/objects deeper than " + std::to_string(kMaxNesting) +
                       " levels; allowed: at most " + std::to_string(kMaxNesting) +
                       " (a scene needs 4)";
            return false;
        }
        std::string segment = segmentForNext();
        Json* slot = slotForNext();
        *slot = std::move(container);
        open_.push_back({slot, std::move(segment), {}});
        return true;
    }

    bool close()
    {
        open_.pop_back();
        return true;
    }

    // The JSON path of the first `depth` open levels: "spheres[0].material".
    std::string pathOf(std::size_t depth) const
    {
        std::string path;
        for (std::size_t i = 1; i < depth; ++i)
            path += open_[i].segment;
        if (path.empty())
            return "the document";
        return path.front() == '.' ? path.substr(1) : path;
    }

    Json& root_;
    UnderflowedLiterals* underflowed_;
    std::vector<Level> open_;
    std::optional<std::string> refusal_;
};

} // namespace

Json parseStrictJson(const std::string& text, const std::string& origin)
{
    Json root;
    StrictBuilder builder(root, nullptr);
    const bool complete = Json::sax_parse(text, &builder);
    if (!complete && builder.refusal())
        throw UsageError(origin + ": " + *builder.refusal());
    return root;
}

UnderflowedLiterals underflowedLiterals(const std::string& text)
{
    Json root;
    UnderflowedLiterals underflowed;
    StrictBuilder builder(root, &underflowed);
    Json::sax_parse(text, &builder);
    return underflowed;
}

} // namespace rc
