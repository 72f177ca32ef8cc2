#include "host/scene/scene_file.h"

#include "host/errors.h"
#include "host/image/image_limits.h"
#include "host/message_text.h"
#include "host/scene/strict_json.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <set>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace rc {

namespace {

using Json = nlohmann::json;

// Closes a file descriptor when it goes out of scope.
struct FileDescriptor {
    int fd;
    explicit FileDescriptor(int descriptor) : fd(descriptor) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() { ::close(fd); }
};

constexpr std::size_t kVectorLength = 3;

// True when `v` lies in [low, high]; compares across signedness without wrapping
// (a JSON integer above INT64_MAX arrives as uint64).
template <class Integer> bool inIntRange(Integer v, int low, int high)
{
    return !std::cmp_less(v, low) && !std::cmp_greater(v, high);
}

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

// A JSON value together with where it is, so every complaint can say so.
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

    Node member(const std::string& key) const
    {
        const Json& obj = object();
        auto it = obj.find(key);
        if (it == obj.end())
            fail("has no \"" + key + "\"; it is required");
        return child(*it, key);
    }

    std::optional<Node> optionalMember(const std::string& key) const
    {
        const Json& obj = object();
        auto it = obj.find(key);
        if (it == obj.end())
            return std::nullopt;
        return child(*it, key);
    }

    // Every key of this object must be one of `allowed`.
    void onlyKeys(const std::set<std::string>& allowed) const
    {
        for (const auto& [key, v] : object().items()) {
            if (allowed.count(key))
                continue;
            std::string list;
            for (const auto& a : allowed)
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
                                  ? inIntRange(value_.get<std::uint64_t>(), low, high)
                                  : inIntRange(value_.get<std::int64_t>(), low, high);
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

    Vec3 vector() const
    {
        if (!value_.is_array() || value_.size() != kVectorLength)
            fail("is " + shown(value_) + "; allowed: an array of 3 numbers");
        return {element(0).number(), element(1).number(), element(2).number()};
    }

    std::size_t arraySize() const
    {
        if (!value_.is_array())
            fail("is " + typeName(value_) + "; allowed: an array");
        return value_.size();
    }

    Node element(std::size_t i) const
    {
        return Node(value_.at(i), path_ + "[" + std::to_string(i) + "]", origin_);
    }

private:
    const Json& object() const
    {
        if (!value_.is_object())
            fail("is " + typeName(value_) + " (" + shown(value_) + "); allowed: an object");
        return value_;
    }

    Node child(const Json& v, const std::string& key) const
    {
        return Node(v, path_.empty() ? key : path_ + "." + key, origin_);
    }

    const Json& value_;
    std::string path_;
    const std::string& origin_;
};

Camera readCamera(const Node& n)
{
    n.onlyKeys({"eye", "viewport"});
    Camera c;
    c.eye = n.member("eye").vector();
    const Node vp = n.member("viewport");
    vp.onlyKeys({"ll", "ul", "lr", "ur"});
    c.lower_left = vp.member("ll").vector();
    c.upper_left = vp.member("ul").vector();
    c.lower_right = vp.member("lr").vector();
    c.upper_right = vp.member("ur").vector();
    return c;
}

Sphere readSphere(const Node& n)
{
    n.onlyKeys({"center", "radius", "color", "material"});
    Sphere s;
    s.center = n.member("center").vector();
    s.radius = n.member("radius").number();
    s.color = n.member("color").vector();
    const Node m = n.member("material");
    m.onlyKeys({"ka", "kd", "ks", "ksp", "ksm"});
    s.material = {m.member("ka").number(), m.member("kd").number(), m.member("ks").number(),
                  m.member("ksp").number(), m.member("ksm").number()};
    return s;
}

Light readLight(const Node& n)
{
    const Node type = n.member("type");
    const std::string kind = type.text();
    if (kind == "ambient") {
        n.onlyKeys({"type", "color"});
        return AmbientLight{n.member("color").vector()};
    }
    if (kind == "directional") {
        n.onlyKeys({"type", "direction", "color"});
        return DirectionalLight{n.member("direction").vector(), n.member("color").vector()};
    }
    if (kind == "point") {
        n.onlyKeys({"type", "position", "color"});
        return PointLight{n.member("position").vector(), n.member("color").vector()};
    }
    type.fail("is " + quotedEscaped(kind) + "; allowed: \"ambient\", \"directional\" or \"point\"");
}

SceneFile readDocument(const Node& root)
{
    root.onlyKeys({"image", "camera", "background", "spheres", "lights"});
    SceneFile file;
    if (auto image = root.optionalMember("image")) {
        image->onlyKeys({"width", "height"});
        file.width = image->member("width").integer(1, kMaxImageSide);
        file.height = image->member("height").integer(1, kMaxImageSide);
    }
    Scene& s = file.scene;
    s.camera = readCamera(root.member("camera"));
    if (auto bg = root.optionalMember("background"))
        s.background = bg->vector();
    const Node spheres = root.member("spheres");
    for (std::size_t i = 0; i < spheres.arraySize(); ++i)
        s.spheres.push_back(readSphere(spheres.element(i)));
    const Node lights = root.member("lights");
    for (std::size_t i = 0; i < lights.arraySize(); ++i)
        s.lights.push_back(readLight(lights.element(i)));
    return file;
}

// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." without the tag.
std::string plainParseMessage(const std::string& what)
{
    const auto close = what.find("] ");
    return close == std::string::npos ? what : what.substr(close + 2);
}

// A read that cannot block or grow without bound: only regular files (a FIFO or a device
// would block forever or never end), opened without waiting for a writer, at most
// kMaxSceneFileBytes.
std::string readSceneText(const std::filesystem::path& path)
{
    const std::string name = "--scene " + path.string();
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw UsageError(name + " cannot be read: " + std::strerror(errno));
    const FileDescriptor file{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        throw UsageError(name + " cannot be read: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        throw UsageError(name + " is a folder; allowed: a JSON file");
    if (!S_ISREG(st.st_mode))
        throw UsageError(
            name + " is not a regular file (a FIFO, socket or device); allowed: " + "a JSON file");
    if (std::uintmax_t(st.st_size) > kMaxSceneFileBytes)
        throw UsageError(name + " is " + std::to_string(st.st_size) + " bytes; allowed: at most " +
                         std::to_string(kMaxSceneFileBytes) + " (64 MiB)");
    std::string text(std::size_t(st.st_size), '\0');
    std::size_t have = 0;
    while (have < text.size()) {
        const ssize_t n = ::read(fd, text.data() + have, text.size() - have);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw UsageError(name + " cannot be read: " + std::strerror(errno));
        if (n == 0)
            break; // it shrank while being read: parse what is there
        have += std::size_t(n);
    }
    text.resize(have);
    return text;
}

} // namespace

SceneFile parseSceneFile(const std::string& text, const std::string& origin)
{
    Json doc;
    try {
        doc = parseStrictJson(text, origin);
    } catch (const Json::parse_error& e) {
        throw UsageError(origin + ": not valid JSON: " + plainParseMessage(e.what()));
    } catch (const Json::out_of_range& e) { // a number beyond double's range
        throw UsageError(origin + ": " + plainParseMessage(e.what()) + "; allowed: finite numbers");
    }
    SceneFile file = readDocument(Node(doc, "", origin));
    validateScene(file.scene, origin);
    return file;
}

SceneFile loadSceneFile(const std::filesystem::path& path)
{
    return parseSceneFile(readSceneText(path), path.string());
}

} // namespace rc
