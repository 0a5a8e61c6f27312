#pragma once
/// Little binary (de)serialisation for checkpoints: raw bytes of trivially copyable values and
/// vectors of them, strings, in a fixed order. Writer and reader share the method name field(),
/// so one function template can list a format's fields for both directions. Same machine and build only (no endianness
/// conversion): a checkpoint is for resuming, not for archiving.
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "jamdem/core/error.hpp"
#include "jamdem/io/text_file.hpp"

namespace jamdem {

/// Writes the fields straight into a file as they come, so that nothing is held in memory.
class BinaryWriter {
public:
    explicit BinaryWriter(AtomicFile& out) : out_(out) {}

    template <class T>
    void field(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        out_.write({reinterpret_cast<const char*>(&value), sizeof(T)});
    }
    template <class T>
    void field(const std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>);
        field<std::uint64_t>(values.size());
        out_.write({reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)});
    }
    void field(const std::string& text) {
        field<std::uint64_t>(text.size());
        out_.write(text);
    }

private:
    AtomicFile& out_;
};

class BinaryReader {
public:
    /// origin names the data in errors.
    BinaryReader(std::string bytes, std::string origin)
        : bytes_(std::move(bytes)), origin_(std::move(origin)) {}

    template <class T>
    void field(T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        std::memcpy(&value, take(sizeof(T)), sizeof(T));
    }
    template <class T>
    void field(std::vector<T>& values) {
        std::uint64_t n = 0;
        field(n);
        if (n > (bytes_.size() - offset_) / sizeof(T)) fail();
        values.resize(n);
        const char* from = take(n * sizeof(T));
        if (n > 0) std::memcpy(values.data(), from, n * sizeof(T));  // data() may be null for 0
    }
    void field(std::string& text) {
        std::uint64_t n = 0;
        field(n);
        if (n > bytes_.size() - offset_) fail();
        text.assign(take(n), n);
    }
    bool at_end() const { return offset_ == bytes_.size(); }

private:
    const char* take(std::size_t n) {
        if (n > bytes_.size() - offset_) fail();
        const char* p = bytes_.data() + offset_;
        offset_ += n;
        return p;
    }
    [[noreturn]] void fail() const {
        throw InputError(origin_ + ": truncated or corrupt; delete it to start the run afresh");
    }

    std::string bytes_;
    std::string origin_;
    std::size_t offset_ = 0;
};

}  // namespace jamdem
