#include "PngImage.h"

#include <png.h>

#include <stdexcept>

namespace glossa::tools {

// libpng's simplified API (libpng ≥ 1.6): the image in memory, deflate-compressed with libpng's
// own filter choice. First the size, then the bytes.
std::string encodePng(const Image& im) {
    if (im.width <= 0 || im.height <= 0 || (im.channels != 1 && im.channels != 3) ||
        im.pixels.size() != static_cast<size_t>(im.width) * im.height * im.channels)
        throw std::invalid_argument("encodePng: inconsistent image");
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(im.width);
    image.height = static_cast<png_uint_32>(im.height);
    image.format = im.channels == 1 ? PNG_FORMAT_GRAY : PNG_FORMAT_RGB;
    png_alloc_size_t size = 0;
    const png_int_32 stride = im.width * im.channels;
    if (!png_image_write_to_memory(&image, nullptr, &size, 0, im.pixels.data(), stride, nullptr))
        throw std::runtime_error(std::string("PNG encoding failed: ") + image.message);
    std::string png(size, '\0');
    if (!png_image_write_to_memory(&image, png.data(), &size, 0, im.pixels.data(), stride, nullptr))
        throw std::runtime_error(std::string("PNG encoding failed: ") + image.message);
    png.resize(size);
    return png;
}

std::string base64(const std::string& bytes) {
    static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
        out += abc[(v >> 18) & 63];
        out += abc[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? abc[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? abc[v & 63] : '=';
    }
    return out;
}

std::string pngDataUri(const Image& image) { return "data:image/png;base64," + base64(encodePng(image)); }

}  // namespace glossa::tools
