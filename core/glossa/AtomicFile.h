// AtomicFile: an output file that appears only when complete. Writers write to temporaryPath()
// and call commit(), which renames it over the final path; if commit() is never reached (an
// exception, bad input found late), the destructor removes the temporary file, so a failed run
// leaves no output file behind.
#pragma once
#include <string>

namespace glossa {

class AtomicFile {
public:
    explicit AtomicFile(std::string final_path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::string& temporaryPath() const { return temp_; }
    const std::string& finalPath() const { return final_; }
    void commit();  // throws FileAccessError ("PATH:0: cannot write (…)") if the rename fails

private:
    std::string final_;
    std::string temp_;
    bool committed_ = false;
};

// Writes `text` to `path` atomically; FileAccessError when it cannot.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace glossa
