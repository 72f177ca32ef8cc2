// The scene file's schema, written once over a JSON node type, so that the fast
// reader (simdjson: host/scene/fast_scene_reader.h) and the checked one (nlohmann, with
// the messages: host/scene/checked_scene_reader.h) read the same fields the same way.
//
// A Node is a JSON value. Each call below either returns what is asked or calls `fail`,
// which throws (the checked node: a UsageError naming the file, the JSON path, the value
// and what is allowed):
//   onlyKeys(KeyList)        an object whose every key is one of these, each at most once
//   member(key)              an object's required member; optionalMember(key) a std::optional
//   number()                 a finite number, as a double
//   integer(low, high)       an integer in [low, high]
//   text()                   a string
//   boolean()                true or false
//   vector()                 an array of 3 numbers
//   forEachElement(f)        an array: f(Node) for each element, in order
//   fail(problem)            refuses this value ("is ...; allowed: ...")
#pragma once

#include "host/image/image_limits.h"
#include "host/message_text.h"
#include "host/scene/scene.h"
#include "host/scene/scene_file.h"

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace rc {

// The keys an object may have.
using KeyList = std::initializer_list<std::string_view>;

namespace schema {

// True when `v` lies in [low, high]; compares across signedness without wrapping (a JSON
// integer above INT64_MAX arrives as uint64).
template <class Integer> bool inIntRange(Integer v, int low, int high)
{
    return !std::cmp_less(v, low) && !std::cmp_greater(v, high);
}

template <class Node> Camera readCamera(const Node& n)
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

template <class Node> Sphere readSphere(const Node& n)
{
    n.onlyKeys({"center", "radius", "color", "material"});
    Sphere s;
    s.center = n.member("center").vector();
    s.radius = n.member("radius").number();
    s.color = n.member("color").vector();
    const Node m = n.member("material");
    m.onlyKeys({"ka", "kd", "ks", "ksp", "ksm", "kr"});
    s.material = {m.member("ka").number(), m.member("kd").number(), m.member("ks").number(),
                  m.member("ksp").number(), m.member("ksm").number()};
    if (auto kr = m.optionalMember("kr"))
        s.material.kr = kr->vector();
    return s;
}

template <class Node> Light readLight(const Node& n)
{
    const Node type = n.member("type");
    const std::string kind = type.text();
    const auto shadows = [&n] {
        const auto flag = n.optionalMember("shadows");
        return flag && flag->boolean();
    };
    if (kind == "ambient") {
        if (auto flag = n.optionalMember("shadows"))
            flag->fail("is given for an ambient light; allowed: \"shadows\" on directional and "
                       "point lights only");
        n.onlyKeys({"type", "color"});
        return AmbientLight{n.member("color").vector()};
    }
    if (kind == "directional") {
        n.onlyKeys({"type", "direction", "color", "shadows"});
        return DirectionalLight{n.member("direction").vector(), n.member("color").vector(),
                                shadows()};
    }
    if (kind == "point") {
        n.onlyKeys({"type", "position", "color", "shadows"});
        return PointLight{n.member("position").vector(), n.member("color").vector(), shadows()};
    }
    type.fail("is " + quotedEscaped(kind) + "; allowed: \"ambient\", \"directional\" or \"point\"");
}

// The whole document. Checks the schema only: validateScene checks the values' ranges.
template <class Node> SceneFile readDocument(const Node& root)
{
    root.onlyKeys({"image", "camera", "background", "spheres", "lights", "max_depth"});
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
    root.member("spheres").forEachElement(
        [&s](const Node& sphere) { s.spheres.push_back(readSphere(sphere)); });
    root.member("lights").forEachElement(
        [&s](const Node& light) { s.lights.push_back(readLight(light)); });
    if (auto depth = root.optionalMember("max_depth"))
        s.max_depth = depth->integer(0, kMostMaxDepth);
    return file;
}

} // namespace schema
} // namespace rc
