#include "PngImage.h"

#include <array>
#include <stdexcept>

namespace glossa::tools {

namespace {

uint32_t crc32(const std::string& data) {
    static const std::array<uint32_t, 256> table = [] {
        std::array<uint32_t, 256> t{};
        for (uint32_t n = 0; n < 256; ++n) {
            uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : data) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

void put32(std::string& s, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
}

void chunk(std::string& png, const char* type, const std::string& data) {
    put32(png, static_cast<uint32_t>(data.size()));
    const std::string body = std::string(type, 4) + data;
    png += body;
    put32(png, crc32(body));
}

// zlib stream (RFC 1950) of stored deflate blocks (RFC 1951 §3.2.4), with its Adler-32.
std::string zlibStored(const std::string& raw) {
    std::string z = "\x78\x01";
    size_t pos = 0;
    do {
        const size_t n = std::min<size_t>(65535, raw.size() - pos);
        const bool last = pos + n == raw.size();
        z += static_cast<char>(last ? 1 : 0);
        z += static_cast<char>(n & 0xFF);
        z += static_cast<char>(n >> 8);
        z += static_cast<char>(~n & 0xFF);
        z += static_cast<char>((~n >> 8) & 0xFF);
        z.append(raw, pos, n);
        pos += n;
    } while (pos < raw.size());
    uint32_t a = 1, b = 0;
    for (unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    put32(z, (b << 16) | a);
    return z;
}

}  // namespace

std::string encodePng(const Image& im) {
    if (im.width <= 0 || im.height <= 0 || (im.channels != 1 && im.channels != 3) ||
        im.pixels.size() != static_cast<size_t>(im.width) * im.height * im.channels)
        throw std::invalid_argument("encodePng: inconsistent image");
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr;
    put32(ihdr, im.width);
    put32(ihdr, im.height);
    ihdr += static_cast<char>(8);                         // bit depth
    ihdr += static_cast<char>(im.channels == 1 ? 0 : 2);  // colour type: grey / RGB
    ihdr += std::string("\0\0\0", 3);                     // deflate, adaptive filtering, no interlace
    chunk(png, "IHDR", ihdr);
    std::string raw;
    const size_t row = static_cast<size_t>(im.width) * im.channels;
    for (int y = 0; y < im.height; ++y) {
        raw += '\0';  // filter type None
        raw.append(reinterpret_cast<const char*>(&im.pixels[y * row]), row);
    }
    chunk(png, "IDAT", zlibStored(raw));
    chunk(png, "IEND", "");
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
