#include "glossa/acoustics/Waveform_io.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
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

Waveform readSoundFile(const std::string& path) {
    SF_INFO info{};
    SndfilePtr f(sf_open(path.c_str(), SFM_READ, &info));
    if (!f) throw InputError(path, 0, std::string("cannot read as sound: ") + sf_strerror(nullptr));
    if (info.channels < 1 || info.samplerate <= 0)
        throw InputError(path, 0, "sound file has no channels or no sample rate");
    Waveform w;
    w.sample_rate_hz = info.samplerate;
    std::vector<double> frame_block(static_cast<size_t>(info.channels) * 65536);
    if (info.frames > 0 && info.frames < (sf_count_t(1) << 34)) w.samples.reserve(static_cast<size_t>(info.frames));
    while (true) {
        const sf_count_t got = sf_readf_double(f.get(), frame_block.data(), 65536);
        if (got <= 0) break;
        for (sf_count_t i = 0; i < got; ++i) w.samples.push_back(frame_block[i * info.channels]);
    }
    for (double x : w.samples)
        if (!std::isfinite(x)) throw InputError(path, 0, "sound file contains NaN or infinite samples");
    return w;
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
        if (!f) throw std::runtime_error(path + ": cannot write (" + sf_strerror(nullptr) + ")");
        sf_command(f.get(), SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);  // no time stamps: reproducible bytes
        std::vector<double> scaled(w.samples.size());
        for (size_t i = 0; i < scaled.size(); ++i) scaled[i] = factor * w.samples[i];
        if (sf_writef_double(f.get(), scaled.data(), static_cast<sf_count_t>(scaled.size())) !=
            static_cast<sf_count_t>(scaled.size()))
            throw std::runtime_error(path + ": write failed");
    }
    out.commit();
    return factor;
}

}  // namespace glossa::acoustics
