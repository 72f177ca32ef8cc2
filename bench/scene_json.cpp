#include "bench/scene_json.h"

#include "host/errors.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace rc::scenes {

namespace {

using Json = nlohmann::json;

Json vector(Vec3 v)
{
    return Json::array({v.x, v.y, v.z});
}

Json cameraJson(const Camera& c)
{
    return {{"eye", vector(c.eye)},
            {"viewport",
             {{"ll", vector(c.lower_left)},
              {"ul", vector(c.upper_left)},
              {"lr", vector(c.lower_right)},
              {"ur", vector(c.upper_right)}}}};
}

Json sphereJson(const Sphere& s)
{
    const Material& m = s.material;
    Json material = {{"ka", m.ka}, {"kd", m.kd}, {"ks", m.ks}, {"ksp", m.ksp}, {"ksm", m.ksm}};
    if (isMirror(m)) // written only where a scene asks
        material["kr"] = vector(m.kr);
    return {{"center", vector(s.center)},
            {"radius", s.radius},
            {"color", vector(s.color)},
            {"material", material}};
}

Json lightJson(const Light& light)
{
    if (const auto* a = std::get_if<AmbientLight>(&light))
        return {{"type", "ambient"}, {"color", vector(a->color)}};
    Json j;
    if (const auto* d = std::get_if<DirectionalLight>(&light)) {
        j = {{"type", "directional"}, {"direction", vector(d->direction)}, {"color", vector(d->color)}};
        if (d->shadows)
            j["shadows"] = true;
        return j;
    }
    const auto& p = std::get<PointLight>(light);
    j = {{"type", "point"}, {"position", vector(p.position)}, {"color", vector(p.color)}};
    if (p.shadows)
        j["shadows"] = true;
    return j;
}

[[noreturn]] void failWriting(const std::filesystem::path& path)
{
    throw RuntimeFailure("cannot write " + path.string() + ": " + std::strerror(errno));
}

} // namespace

// One line per sphere and light: readable, and small enough at 100,000 spheres.
std::string sceneFileText(const Scene& scene, int width, int height)
{
    std::string text = "{\n";
    text += R"( "image": )" + Json{{"width", width}, {"height", height}}.dump() + ",\n";
    text += R"( "camera": )" + cameraJson(scene.camera).dump() + ",\n";
    text += R"( "background": )" + vector(scene.background).dump() + ",\n";
    text += R"( "spheres": [)";
    for (std::size_t k = 0; k < scene.spheres.size(); ++k)
        text += (k ? ",\n  " : "\n  ") + sphereJson(scene.spheres[k]).dump();
    text += "\n ],\n";
    text += R"( "lights": [)";
    for (std::size_t k = 0; k < scene.lights.size(); ++k)
        text += (k ? ",\n  " : "\n  ") + lightJson(scene.lights[k]).dump();
    text += "\n ]";
    if (scene.max_depth != kDefaultMaxDepth)
        text += ",\n \"max_depth\": " + std::to_string(scene.max_depth);
    text += "\n}\n";
    return text;
}

void writeSceneFile(const std::filesystem::path& path, const Scene& scene, int width, int height)
{
    const std::string text = sceneFileText(scene, width, height);
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
            failWriting(path);
        out << text;
        out.flush();
        if (!out) {
            const int error = errno;
            std::remove(temporary.c_str());
            errno = error;
            failWriting(path);
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int error = errno;
        std::remove(temporary.c_str());
        errno = error;
        failWriting(path);
    }
}

} // namespace rc::scenes
