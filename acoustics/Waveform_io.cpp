#include "glossa/acoustics/Waveform_io.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"

namespace glossa::acoustics {
namespace {

struct SndfileCloser {
    void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndfilePtr = std::unique_ptr<SNDFILE, SndfileCloser>;

}  // namespace

double peakAbs(const Waveform& w) {
    double m = 0;
    for (double x : w.samples) m = std::max(m, std::abs(x));
    return m;
}

namespace {

// Reads channel 1 of an open file. The header's frame count is not trusted (a truncated
// recording declares more data than it holds): only the frames libsndfile actually delivers
// are kept, read in blocks of bounded size whatever the channel count.
Waveform readOpenSound(SNDFILE* f, const SF_INFO& info, const std::string& name) {
    if (info.channels < 1 || info.samplerate <= 0)
        throw InputError(name, 0, "sound file has no channels or no sample rate");
    Waveform w;
    w.sample_rate_hz = info.samplerate;
    const sf_count_t block_frames = std::max<sf_count_t>(1, 65536 / info.channels);
    std::vector<double> block(static_cast<size_t>(block_frames * info.channels));
    while (true) {
        const sf_count_t got = sf_readf_double(f, block.data(), block_frames);
        if (got <= 0) break;
        for (sf_count_t i = 0; i < got; ++i) w.samples.push_back(block[static_cast<size_t>(i * info.channels)]);
    }
    if (sf_error(f) != SF_ERR_NO_ERROR && w.samples.empty())
        throw InputError(name, 0, std::string("cannot read the sound data: ") + sf_strerror(f));
    for (double x : w.samples)
        if (!std::isfinite(x)) throw InputError(name, 0, "sound file contains NaN or infinite samples");
    return w;
}

// A sound file held in memory, for libsndfile's virtual I/O.
struct MemoryFile {
    const unsigned char* data;
    sf_count_t size, pos = 0;
};

SF_VIRTUAL_IO memoryIo() {
    SF_VIRTUAL_IO io{};
    io.get_filelen = [](void* u) { return static_cast<MemoryFile*>(u)->size; };
    io.seek = [](sf_count_t offset, int whence, void* u) {
        auto* m = static_cast<MemoryFile*>(u);
        const sf_count_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? m->pos : m->size;
        m->pos = std::clamp<sf_count_t>(base + offset, 0, m->size);
        return m->pos;
    };
    io.read = [](void* ptr, sf_count_t count, void* u) {
        auto* m = static_cast<MemoryFile*>(u);
        const sf_count_t n = std::clamp<sf_count_t>(count, 0, m->size - m->pos);
        std::copy_n(m->data + m->pos, n, static_cast<unsigned char*>(ptr));
        m->pos += n;
        return n;
    };
    io.write = [](const void*, sf_count_t, void*) { return sf_count_t(0); };
    io.tell = [](void* u) { return static_cast<MemoryFile*>(u)->pos; };
    return io;
}

}  // namespace

Waveform readSoundFile(const std::string& path) {
    SF_INFO info{};
    SndfilePtr f(sf_open(path.c_str(), SFM_READ, &info));
    if (!f) {
        const std::string problem = std::string("cannot read as sound: ") + sf_strerror(nullptr);
        // A file that opens is not a sound; one that does not open is not there (or not ours).
        if (!inputFileProblem(path).empty()) throw FileAccessError(path, problem);
        throw InputError(path, 0, problem);
    }
    return readOpenSound(f.get(), info, path);
}

Waveform readSoundBytes(std::string_view bytes, const std::string& name) {
    MemoryFile m{reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<sf_count_t>(bytes.size())};
    SF_VIRTUAL_IO io = memoryIo();
    SF_INFO info{};
    SndfilePtr f(sf_open_virtual(&io, SFM_READ, &info, &m));
    if (!f) throw InputError(name, 0, std::string("cannot read as sound: ") + sf_strerror(nullptr));
    return readOpenSound(f.get(), info, name);
}

double writeWav(const std::string& path, const Waveform& w, const WavScaling& scaling, SampleFormat format) {
    for (double x : w.samples)
        if (!std::isfinite(x)) throw std::runtime_error(path + ": refusing to write NaN/infinite audio");
    const double peak = peakAbs(w);
    const double peak_target = std::pow(10.0, scaling.peak_dbfs / 20);
    double factor = (peak > 0) ? peak_target / peak : 1.0;
    if (scaling.full_scale_pa > 0) factor = std::min(1.0 / scaling.full_scale_pa, factor);

    SF_INFO info{};
    info.samplerate = static_cast<int>(std::lround(w.sample_rate_hz));
    info.channels = 1;
    info.format = SF_FORMAT_WAV | (format == SampleFormat::pcm16   ? SF_FORMAT_PCM_16
                                   : format == SampleFormat::pcm24 ? SF_FORMAT_PCM_24
                                                                   : SF_FORMAT_FLOAT);
    AtomicFile out(path);
    {
        SndfilePtr f(sf_open(out.temporaryPath().c_str(), SFM_WRITE, &info));
        if (!f) throw FileAccessError(path, std::string("cannot write (") + sf_strerror(nullptr) + ")");
        sf_command(f.get(), SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);  // no time stamps: reproducible bytes
        std::vector<double> scaled(w.samples.size());
        for (size_t i = 0; i < scaled.size(); ++i) scaled[i] = factor * w.samples[i];
        if (sf_writef_double(f.get(), scaled.data(), static_cast<sf_count_t>(scaled.size())) !=
            static_cast<sf_count_t>(scaled.size()))
            throw FileAccessError(path, "write failed");
    }
    out.commit();
    return factor;
}

}  // namespace glossa::acoustics
