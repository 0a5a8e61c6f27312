#pragma once
/// Exclusive advisory locks between processes: flock(2) on a lock file. The kernel releases a
/// lock when its holder's file is closed, so a process that dies (even by SIGKILL) leaves no
/// stale lock; the file itself stays, holding the last holder's PID and host for messages.
/// Two FileLocks on one file conflict even inside one process. What flock guarantees on network
/// file systems: docs/sweep.md, "Concurrent sweeps".
#include <string>

namespace jamdem {

class FileLock {
public:
    /// Takes the lock on `path` (creating the file) without waiting and writes this process's
    /// PID and host into it. Throws BusyError "<what>: in use by process <pid> on <host>" when
    /// another holds it, IoError naming `path` and the system's reason when the file cannot be
    /// created or locked.
    static FileLock try_acquire(const std::string& path, const std::string& what);
    /// Takes the lock on `path`, waiting while another process holds it. Throws IoError.
    static FileLock acquire(const std::string& path);

    FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    FileLock& operator=(FileLock&&) = delete;
    FileLock(const FileLock&) = delete;
    ~FileLock();

private:
    explicit FileLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};

}  // namespace jamdem
