// An RGBA8 frame, and writing/reading it as BMP or PNG.
#pragma once

#include "host/image/aligned_allocator.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rc {

inline constexpr int kBytesPerPixel = 4; // R, G, B, A

// Row 0 is the bottom row (docs/spec.md's j = 0), which is also the order BMP files and
// OpenGL textures use, so neither path has to flip.
struct Image {
    int width = 0;
    int height = 0;
    // width * height * 4 bytes, bottom row first; page-aligned so a CPU device can render
    // straight into it
    std::vector<std::uint8_t, FrameAllocator<std::uint8_t>> rgba;

    Image() = default;
    Image(int w, int h)
        : width(w), height(h), rgba(std::size_t(w) * std::size_t(h) * kBytesPerPixel)
    {
    }

    std::uint8_t* pixel(int i, int j)
    {
        return &rgba[(std::size_t(j) * width + i) * kBytesPerPixel];
    }
    const std::uint8_t* pixel(int i, int j) const
    {
        return &rgba[(std::size_t(j) * width + i) * kBytesPerPixel];
    }
};

enum class ImageFormat { Bmp, Png };

// The format named by the file's extension (.bmp or .png, any case); UsageError otherwise.
ImageFormat imageFormatFor(const std::filesystem::path& path);

// Writes `image` to `path` atomically: into a temporary file in the same folder, then
// renamed into place, so a failure leaves no partial file (nor does a fatal signal, once
// installSignalCleanup() has run). A new file gets 0666 less the umask; a replaced file
// keeps its permission bits. BMP is 24-bit, rows bottom-up.
// Throws RuntimeFailure naming the path and the reason.
void writeImage(const std::filesystem::path& path, const Image& image);

// Same, but never replaces an existing file: returns false, writing nothing, if `path`
// exists.
bool writeImageIfAbsent(const std::filesystem::path& path, const Image& image);

// Throws RuntimeFailure, as writeNumberedImage would, where every PREFIX-NNNN.bmp in
// `folder` is taken: found before a render, not after it.
void checkFreeNumberedName(const std::filesystem::path& folder, const std::string& prefix);

// Writes a BMP named PREFIX-0001.bmp, -0002 ... (the first free number) into `folder`,
// never overwriting; returns its path.
std::filesystem::path writeNumberedImage(const std::filesystem::path& folder,
                                         const std::string& prefix, const Image& image);

// Reads a BMP or PNG (any stb-readable file) into RGBA8, bottom row first.
Image readImage(const std::filesystem::path& path);

} // namespace rc
