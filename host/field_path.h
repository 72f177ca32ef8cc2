// A field's JSON path for a message ("spheres[3].material.ka"), spelled out only when a
// message needs it, so that checking a scene of 100,000 spheres builds no strings.
#pragma once

#include <cstddef>
#include <string>

namespace rc {

class FieldPath {
public:
    // A top-level field: "camera.eye", "spheres".
    FieldPath(const char* root) : root_(root) {} // NOLINT: implicit, as a literal is a path

    // This path and then `segment` (".radius", "[0]"). Refers to this path: keep it no
    // longer than this one.
    FieldPath operator+(const char* segment) const& { return FieldPath(this, segment, kNoIndex); }
    FieldPath operator+(const char* segment) const&& = delete; // would outlive its parent

    // Element `index` of this array: "spheres[3]". Refers to this path, as above.
    FieldPath operator[](std::size_t index) const& { return FieldPath(this, "", index); }
    FieldPath operator[](std::size_t index) const&& = delete;

    std::string text() const
    {
        if (!parent_)
            return root_;
        std::string path = parent_->text() + root_;
        if (index_ != kNoIndex)
            path += "[" + std::to_string(index_) + "]";
        return path;
    }

private:
    static constexpr std::size_t kNoIndex = ~std::size_t(0);

    FieldPath(const FieldPath* parent, const char* segment, std::size_t index)
        : parent_(parent), root_(segment), index_(index)
    {
    }

    const FieldPath* parent_ = nullptr;
    const char* root_; // the whole path, or after a parent the segment
    std::size_t index_ = kNoIndex;
};

} // namespace rc
