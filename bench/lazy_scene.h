// A benchmark's named scene, generated on first use only, so that a filtered run pays for
// nothing else.
#pragma once

#include "host/scene/scene.h"

#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace rc::bench {

class LazyScene {
public:
    LazyScene(std::string name, std::function<Scene()> make)
        : name_(std::move(name)), make_(std::move(make))
    {
    }

    const std::string& name() const { return name_; }

    const Scene& scene()
    {
        if (!scene_)
            scene_ = make_();
        return *scene_;
    }

private:
    std::string name_;
    std::function<Scene()> make_;
    std::optional<Scene> scene_;
};

} // namespace rc::bench
