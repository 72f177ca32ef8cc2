// An image file being written: invisible until it is committed, so that no run, however it
// ends, leaves part of an image behind.
//
// Where the file system can (O_TMPFILE: ext4, xfs, btrfs, tmpfs), the bytes go into an
// unnamed file in the target's folder, which the kernel frees if the process dies at any
// moment before the commit gives it a name; no signal handler is needed for that, so it
// holds whatever handlers the OpenCL driver's libraries install (LLVM's own among them).
// Elsewhere a named temporary file ".raycaster-XXXXXXXX.tmp" is used, which a fatal signal
// removes (host/image/signal_cleanup.h). Both are made and named relative to the folder
// opened at the start, so a folder renamed during the write does not matter.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace rc {

class TemporaryFile {
public:
    // Opens `target`'s folder and a file in it; throws RuntimeFailure where it cannot.
    explicit TemporaryFile(const std::filesystem::path& target);
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile(); // an uncommitted file is gone after this

    void append(const void* data, int size);

    // Flushes the file and gives it the target's name. With `overwrite` false an existing
    // target is left alone and false returned (linking refuses to replace, so no check can
    // race); with it true a target is replaced, keeping only its read/write/execute bits.
    bool commit(bool overwrite);

    // Whether the bytes went into an unnamed file (O_TMPFILE) rather than a named one.
    bool unnamed() const { return temporary_name_.empty(); }

    // Why no file can be made for `target` in its folder, or nullopt: found by making one
    // as the write will, and dropping it, so that nothing is left even if a signal comes.
    // access(W_OK) is not enough: it passes root for folders no one can write (/proc).
    static std::optional<std::string> creationProblem(const std::filesystem::path& target);

private:
    TemporaryFile(const std::filesystem::path& target, bool throwing);
    void open();
    void openNamed();
    void openFailed(int error); // throws where throwing_, else records it
    bool giveName(const std::string& name); // links the open file as `name`; false with errno
    std::string freshName() const;
    void keepModeOfTarget();
    [[noreturn]] void fail(int error) const;

    std::filesystem::path target_;
    std::filesystem::path folder_;
    std::string target_name_;
    int folder_fd_ = -1;
    int fd_ = -1;
    std::string temporary_name_; // the named temporary's name in the folder, if one was made
    bool failed_ = false;
    int error_ = 0;
    bool throwing_ = true;
    int open_error_ = 0; // what kept it from being made, where not throwing_
};

} // namespace rc
