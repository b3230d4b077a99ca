#pragma once
/// @file
/// Owning wrapper of an HDF5 C API identifier (hid_t), so that no file, group,
/// dataset, dataspace, datatype, attribute or property list leaks when a check
/// throws half-way through a read. Internal to ocpaudit_importers (the tests
/// use it too, to write malformed files).

#include <hdf5.h>

#include <string>
#include <utility>

namespace ocpaudit::detail {

class hdf5_handle {
public:
    using closer = herr_t (*)(hid_t);

    hdf5_handle() = default;
    /// Takes ownership of @p id (which may be negative, i.e. a failed call).
    hdf5_handle(hid_t id, closer close) : m_id(id), m_close(close) {}
    hdf5_handle(const hdf5_handle&) = delete;
    hdf5_handle& operator=(const hdf5_handle&) = delete;
    hdf5_handle(hdf5_handle&& other) noexcept
        : m_id(std::exchange(other.m_id, H5I_INVALID_HID)), m_close(other.m_close) {}
    hdf5_handle& operator=(hdf5_handle&& other) noexcept
    {
        if (this != &other) {
            reset();
            m_id = std::exchange(other.m_id, H5I_INVALID_HID);
            m_close = other.m_close;
        }
        return *this;
    }
    ~hdf5_handle() { reset(); }

    [[nodiscard]] hid_t get() const { return m_id; }
    [[nodiscard]] bool valid() const { return m_id >= 0; }
    explicit operator bool() const { return valid(); }

    void reset()
    {
        if (m_id >= 0 && m_close != nullptr) m_close(m_id);
        m_id = H5I_INVALID_HID;
    }

private:
    hid_t m_id = H5I_INVALID_HID;
    closer m_close = nullptr;
};

/// The innermost description on HDF5's default error stack (e.g. "bad symbol
/// table node signature"), or "no detail" when the stack is empty.
[[nodiscard]] std::string hdf5_error_text();

/// Switches off HDF5's printing of its error stack to stderr; the reader turns
/// every failure into an input_error instead.
void silence_hdf5_errors();

} // namespace ocpaudit::detail
