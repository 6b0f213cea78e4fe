#include "glossa/AtomicFile.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "glossa/InputError.h"

namespace glossa {

AtomicFile::AtomicFile(std::string final_path)
    : final_(std::move(final_path)),
      // Same folder as the target so that rename() is atomic; the pid keeps parallel runs apart.
      temp_(final_ + ".tmp" + std::to_string(::getpid())) {}

AtomicFile::~AtomicFile() {
    if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
    if (std::rename(temp_.c_str(), final_.c_str()) != 0)
        throw FileAccessError(final_, std::string("cannot write (") + std::strerror(errno) + ")");
    committed_ = true;
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
    AtomicFile f(path);
    {
        std::ofstream out(f.temporaryPath(), std::ios::binary);
        if (!out) throw FileAccessError(path, std::string("cannot write (") + std::strerror(errno) + ")");
        out << text;
        if (!out.flush()) throw FileAccessError(path, "write failed");
    }
    f.commit();
}

}  // namespace glossa
