// PngImage: an 8-bit greyscale or RGB image as PNG bytes (libpng), and base64 (RFC 4648) for
// data: URIs in SVG and HTML.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace glossa::tools {

struct Image {
    int width = 0, height = 0, channels = 1;  // 1: grey, 3: RGB
    std::vector<uint8_t> pixels;              // rows top → bottom, channels interleaved
    uint8_t* at(int x, int y) { return &pixels[(static_cast<size_t>(y) * width + x) * channels]; }
};

std::string encodePng(const Image& image);
std::string base64(const std::string& bytes);
std::string pngDataUri(const Image& image);  // "data:image/png;base64,…"

}  // namespace glossa::tools
