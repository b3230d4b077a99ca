#include "ocpaudit/importers/solution_reader.hpp"

#include "raw_readers.hpp"

#include "hdf5_handle.hpp"
#include "sandbox.hpp"
#include "sandbox_supervisor.hpp"
#include "solution_codec.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace ocpaudit {

namespace {

using detail::hdf5_handle;

constexpr const char* format_tag = "ocpaudit-solution";

// NOTE: bounds for metadata that read_limits does not cover. A real file has
// a handful of short strings and parameters; a hostile one may declare
// gigabytes, and these are checked before anything is allocated.
constexpr std::size_t max_string_bytes = 64 * 1024;
constexpr hsize_t max_parameters = 1024;
constexpr std::size_t max_member_name_bytes = 256;
/// Digits of a member name that can still be an index: 10^19 - 1 fits std::uint64_t.
constexpr std::size_t max_index_digits = 19;
/// Members listed in a message about a group's names.
constexpr std::size_t max_listed_members = 10;

/// The rank of a dataset and its shape in the layout's notation, e.g. rank 2
/// "(N,nx)": what the reader must know to read it into a vector or a matrix.
/// The extents themselves are validate_solution's (validate_solution.hpp).
struct shape {
    int rank = 1;
    const char* notation = "(N)";
};

std::string extents_text(int rank, const std::array<hsize_t, H5S_MAX_RANK>& dims)
{
    std::vector<hsize_t> extents(dims.begin(), dims.begin() + rank);
    return fmt::format("({})", fmt::join(extents, ","));
}

std::string join_path(const std::string& parent, const std::string& name)
{
    return parent == "/" ? "/" + name : parent + "/" + name;
}

std::string attribute_path(const std::string& object, const std::string& name)
{
    return object == "/" ? "/@" + name : object + "/@" + name;
}

std::string describe_type(hid_t type)
{
    const auto bits = H5Tget_size(type) * 8;
    switch (H5Tget_class(type)) {
    case H5T_INTEGER: return fmt::format("integer ({} bits)", bits);
    case H5T_FLOAT: return fmt::format("float{}", bits);
    case H5T_STRING: return "string";
    case H5T_COMPOUND: return "compound";
    case H5T_ENUM: return "enum";
    case H5T_ARRAY: return "array";
    case H5T_VLEN: return "variable-length sequence";
    case H5T_OPAQUE: return "opaque";
    case H5T_BITFIELD: return "bitfield";
    case H5T_REFERENCE: return "reference";
    case H5T_TIME: return "time";
    default: return "an unknown type";
    }
}

/// Comma-separated component names, each trimmed of surrounding blanks.
std::vector<std::string> split_names(const std::string& text)
{
    std::vector<std::string> names;
    std::size_t begin = 0;
    for (;;) {
        const auto end = text.find(',', begin);
        auto item = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        const auto first = item.find_first_not_of(" \t");
        const auto last = item.find_last_not_of(" \t");
        names.push_back(first == std::string::npos ? std::string() : item.substr(first, last - first + 1));
        if (end == std::string::npos) return names;
        begin = end + 1;
    }
}

/// @throws input_error "<path>: found ..., expected ..." unless @p path names a
///         readable regular file with an HDF5 signature.
void check_readable_file(const std::string& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw_input_error(path, fmt::format("a file that cannot be opened ({})", std::strerror(errno)),
                          "a readable HDF5 solution file");
    struct stat info {};
    const bool stat_ok = ::fstat(fd, &info) == 0;
    ::close(fd);
    if (!stat_ok || !S_ISREG(info.st_mode))
        throw_input_error(path, "something that is not a regular file", "a readable HDF5 solution file");
}

struct attribute_names {
    std::vector<std::string> names;
    bool too_many = false;
    bool overlong = false;
};

herr_t collect_attribute_name(hid_t /*object*/, const char* name, const H5A_info_t* /*info*/, void* data) noexcept
{
    auto* collected = static_cast<attribute_names*>(data);
    collected->too_many = collected->names.size() == max_parameters;
    collected->overlong = ::strnlen(name, max_member_name_bytes + 1) > max_member_name_bytes;
    if (collected->too_many || collected->overlong) return 1;
    try {
        collected->names.emplace_back(name);
    } catch (...) {
        return -1; // NOTE: no exception may cross HDF5's C frames.
    }
    return 0;
}

/// Whether @p bytes hold the HDF5 signature where a file may hold it: byte 0,
/// or (a user block before it) 512, 1024, 2048, ... (the HDF5 specification,
/// "Format Signature").
bool has_hdf5_signature(std::string_view bytes)
{
    static constexpr std::string_view signature("\x89HDF\r\n\x1a\n", 8);
    for (std::size_t at = 0; at + signature.size() <= bytes.size(); at = at == 0 ? 512 : 2 * at)
        if (bytes.substr(at, signature.size()) == signature) return true;
    return false;
}

class file_reader {
public:
    file_reader(std::string path, const read_limits& limits) : m_path(std::move(path)), m_limits(limits) {}
    /// Reads the file image @p image (HDF5's core driver) instead of a file;
    /// @p name stands for the file in messages.
    file_reader(std::string name, std::string_view image, const read_limits& limits)
        : m_path(std::move(name)), m_limits(limits), m_image(image)
    {
    }

    solution read()
    {
        if (m_image) {
            detail::silence_hdf5_errors();
            if (!has_hdf5_signature(*m_image))
                throw_input_error(m_path, "a file without an HDF5 signature", "an HDF5 solution file");
            m_file = open_image(*m_image);
        } else {
            check_readable_file(m_path);
            detail::silence_hdf5_errors();
            if (H5Fis_hdf5(m_path.c_str()) <= 0)
                throw_input_error(m_path, "a file without an HDF5 signature", "an HDF5 solution file");
            m_file = hdf5_handle(H5Fopen(m_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
        }
        if (!m_file)
            throw_input_error(m_path, fmt::format("a file HDF5 cannot open ({})", detail::hdf5_error_text()),
                              "a well-formed HDF5 file");
        const hdf5_handle root(H5Gopen2(m_file.get(), "/", H5P_DEFAULT), H5Gclose);
        if (!root) fail("/", unreadable("group"), "a readable root group");

        solution sol;
        sol.source = m_path;
        read_header(root.get(), sol);

        const auto phases = open_object(root.get(), "/", "phases", H5I_GROUP);
        const auto names = members(phases.get(), "/phases", static_cast<hsize_t>(m_limits.max_phases), "max_phases");
        check_contiguous(names, "/phases", "phase");
        for (std::size_t k = 0; k < names.size(); ++k) sol.phases.push_back(read_phase(phases.get(), k));

        read_knots(root.get(), sol);
        return sol;
    }

private:
    std::string m_path;
    read_limits m_limits;
    std::optional<std::string_view> m_image;
    hdf5_handle m_file;

    /// The file in @p image, through the core driver: HDF5 copies the image and
    /// reads nothing from disk; an invalid handle when HDF5 refuses it.
    hdf5_handle open_image(std::string_view image) const
    {
        const hdf5_handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        // NOTE: 64 KiB: the core driver's growth increment, unused read-only.
        if (!fapl || H5Pset_fapl_core(fapl.get(), 64 * 1024, false) < 0 ||
            H5Pset_file_image(fapl.get(), const_cast<char*>(image.data()), image.size()) < 0)
            return {};
        return hdf5_handle(H5Fopen(m_path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
    }

    [[noreturn]] void fail(const std::string& piece, const std::string& found, const std::string& expected) const
    {
        throw_input_error(m_path + ": " + piece, found, expected);
    }

    static std::string unreadable(const char* what)
    {
        return fmt::format("an unreadable {} (HDF5: {})", what, detail::hdf5_error_text());
    }

    bool has_link(hid_t loc, const std::string& piece, const char* name) const
    {
        const htri_t exists = H5Lexists(loc, name, H5P_DEFAULT);
        if (exists < 0) fail(piece, unreadable("link"), "a readable link");
        return exists > 0;
    }

    /// Opens the hard link @p name of @p loc, which must be an object of type @p want.
    hdf5_handle open_object(hid_t loc, const std::string& parent, const char* name, H5I_type_t want) const
    {
        const auto piece = join_path(parent, name);
        const char* expected = want == H5I_GROUP ? "a group" : "a dataset";
        if (!has_link(loc, piece, name)) fail(piece, "nothing", expected);
        H5L_info_t link{};
        if (H5Lget_info(loc, name, &link, H5P_DEFAULT) < 0) fail(piece, unreadable("link"), expected);
        // NOTE: a soft or external link could point anywhere, including into
        // another file the auditor never asked to read; only hard links are
        // followed.
        if (link.type == H5L_TYPE_EXTERNAL) fail(piece, "an external link", fmt::format("{} in this file (links are refused)", expected));
        if (link.type != H5L_TYPE_HARD) fail(piece, "a soft link", fmt::format("{} (links are refused)", expected));
        hdf5_handle object(H5Oopen(loc, name, H5P_DEFAULT), H5Oclose);
        if (!object) fail(piece, unreadable("object"), expected);
        const H5I_type_t type = H5Iget_type(object.get());
        if (type != want)
            fail(piece, type == H5I_GROUP ? "a group" : type == H5I_DATASET ? "a dataset" : "a named datatype", expected);
        return object;
    }

    /// Names of the members of @p group, refused beyond @p limit members.
    std::vector<std::string> members(hid_t group, const std::string& piece, hsize_t limit, const char* limit_name) const
    {
        H5G_info_t info{};
        if (H5Gget_info(group, &info) < 0) fail(piece, unreadable("group"), "a readable group");
        if (info.nlinks > limit)
            fail(piece, fmt::format("{} members", info.nlinks), fmt::format("at most {} (read_limits::{})", limit, limit_name));
        std::vector<std::string> names;
        for (hsize_t i = 0; i < info.nlinks; ++i) {
            const ssize_t length = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
            if (length < 0) fail(piece, unreadable("member name"), "readable member names");
            if (static_cast<std::size_t>(length) > max_member_name_bytes)
                fail(piece, fmt::format("a member name of {} bytes", length), "decimal member names");
            std::string name(static_cast<std::size_t>(length) + 1, '\0');
            if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0)
                fail(piece, unreadable("member name"), "readable member names");
            name.resize(static_cast<std::size_t>(length));
            names.push_back(std::move(name));
        }
        return names;
    }

    /// The members must be named 0 .. n-1 in decimal, without gaps or extras.
    void check_contiguous(const std::vector<std::string>& names, const std::string& piece, const char* what) const
    {
        const auto n = names.size();
        std::vector<bool> present(n, false);
        for (const auto& name : names) {
            const bool decimal = !name.empty() && name.size() <= max_index_digits &&
                                 name.find_first_not_of("0123456789") == std::string::npos &&
                                 (name == "0" || name[0] != '0');
            if (!decimal)
                fail(join_path(piece, name), "an unexpected member",
                     fmt::format("only {} groups named 0..{}", what, n - 1));
            const auto index = std::stoull(name);
            if (index < n) present[index] = true;
        }
        for (std::size_t k = 0; k < n; ++k) {
            if (present[k]) continue;
            std::vector<std::string> listed(names.begin(), names.begin() + std::min(n, max_listed_members));
            fail(join_path(piece, std::to_string(k)), fmt::format("nothing (members: {})", fmt::join(listed, ", ")),
                 fmt::format("a {} group: {} groups are named 0..{} without gaps", what, what, n - 1));
        }
    }

    std::optional<hdf5_handle> open_attribute(hid_t object, const std::string& piece, const char* name,
                                              bool required, const char* expected) const
    {
        const htri_t exists = H5Aexists(object, name);
        if (exists < 0) fail(piece, unreadable("attribute"), expected);
        if (exists == 0) {
            if (required) fail(piece, "no such attribute", expected);
            return std::nullopt;
        }
        hdf5_handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
        if (!attr) fail(piece, unreadable("attribute"), expected);
        const hdf5_handle space(H5Aget_space(attr.get()), H5Sclose);
        if (!space) fail(piece, unreadable("dataspace"), expected);
        const H5S_class_t cls = H5Sget_simple_extent_type(space.get());
        const hssize_t points = H5Sget_simple_extent_npoints(space.get());
        if (cls != H5S_SCALAR && !(cls == H5S_SIMPLE && points == 1))
            fail(piece, cls == H5S_NULL ? std::string("an empty attribute") : fmt::format("{} values", points), fmt::format("one value: {}", expected));
        return attr;
    }

    /// A string attribute: fixed length (as MATLAB writes, null- or
    /// space-padded) or variable length (as h5py writes), ASCII or UTF-8.
    std::optional<std::string> read_string(hid_t object, const std::string& object_path, const char* name,
                                           bool required, const char* expected) const
    {
        const auto piece = attribute_path(object_path, name);
        const auto attr = open_attribute(object, piece, name, required, expected);
        if (!attr) return std::nullopt;
        const hdf5_handle type(H5Aget_type(attr->get()), H5Tclose);
        if (!type) fail(piece, unreadable("datatype"), expected);
        if (H5Tget_class(type.get()) != H5T_STRING) fail(piece, describe_type(type.get()), expected);
        const H5T_cset_t cset = H5Tget_cset(type.get());
        const htri_t variable = H5Tis_variable_str(type.get());
        if (variable < 0 || cset < 0) fail(piece, unreadable("string type"), expected);

        hdf5_handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
        if (!memory || H5Tset_cset(memory.get(), cset) < 0) fail(piece, unreadable("string type"), expected);
        if (variable > 0) {
            char* value = nullptr;
            if (H5Tset_size(memory.get(), H5T_VARIABLE) < 0 || H5Aread(attr->get(), memory.get(), &value) < 0)
                fail(piece, unreadable("string"), expected);
            const std::unique_ptr<char, herr_t (*)(void*)> owned(value, H5free_memory);
            if (value == nullptr) return std::string();
            const auto length = ::strnlen(value, max_string_bytes + 1);
            if (length > max_string_bytes)
                fail(piece, "a string longer than the limit", fmt::format("at most {} bytes", max_string_bytes));
            return std::string(value, length);
        }
        const std::size_t size = H5Tget_size(type.get());
        if (size == 0 || size > max_string_bytes)
            fail(piece, fmt::format("a string of {} bytes", size), fmt::format("at most {} bytes", max_string_bytes));
        std::string value(size, '\0');
        if (H5Tset_size(memory.get(), size) < 0 || H5Tset_strpad(memory.get(), H5T_STR_NULLPAD) < 0 ||
            H5Aread(attr->get(), memory.get(), value.data()) < 0)
            fail(piece, unreadable("string"), expected);
        value.resize(std::strlen(value.c_str()));
        // NOTE: MATLAB pads fixed-length strings with blanks (H5T_STR_SPACEPAD).
        value.erase(value.find_last_not_of(' ') + 1);
        return value;
    }

    /// A numeric (integer or floating-point) scalar attribute, as a double.
    double read_number(hid_t attr, const std::string& piece) const
    {
        const hdf5_handle type(H5Aget_type(attr), H5Tclose);
        if (!type) fail(piece, unreadable("datatype"), "a float64 scalar");
        const auto cls = H5Tget_class(type.get());
        if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(piece, describe_type(type.get()), "a float64 scalar");
        double value = 0;
        if (H5Aread(attr, H5T_NATIVE_DOUBLE, &value) < 0) fail(piece, unreadable("number"), "a float64 scalar");
        return value;
    }

    void read_header(hid_t root, solution& sol)
    {
        const auto format = read_string(root, "/", "format", true, "the string 'ocpaudit-solution'");
        if (*format != format_tag) fail("/@format", fmt::format("'{}'", *format), fmt::format("'{}'", format_tag));

        const auto version = open_attribute(root, "/@format_version", "format_version", true, "the integer 1");
        {
            const hdf5_handle type(H5Aget_type(version->get()), H5Tclose);
            if (!type) fail("/@format_version", unreadable("datatype"), "the integer 1");
            if (H5Tget_class(type.get()) != H5T_INTEGER) fail("/@format_version", describe_type(type.get()), "an integer");
            long long value = 0;
            if (H5Aread(version->get(), H5T_NATIVE_LLONG, &value) < 0)
                fail("/@format_version", unreadable("integer"), "the integer 1");
            // NOTE: checked here already, not only by validate_solution, so that a
            // later version's file is refused by its version before its layout.
            check_format_version(value, m_path + ": /@format_version");
            sol.format_version = static_cast<int>(value);
        }

        sol.model = *read_string(root, "/", "model", true, "a string naming the dynamics model");
        const auto cost_text = *read_string(root, "/", "cost", true, "'minimum-time' or 'mayer'");
        sol.cost = parse_cost_kind(cost_text, m_path + ": /@cost");
        sol.producer = read_string(root, "/", "producer", false, "a free-text string").value_or("");
        sol.parameters = read_parameters(root, "parameters", "one attribute per model parameter");
        // NOTE: optional (added after the first draft of version 1): a file
        // without it has no free scalars.
        if (has_link(root, "/static_parameters", "static_parameters"))
            sol.static_parameters =
                read_parameters(root, "static_parameters", "one attribute per free scalar of the solution");
    }

    /// The float64 scalar attributes of the group @p name of the root.
    std::map<std::string, double> read_parameters(hid_t root, const char* name_of_group, const char* one_each) const
    {
        const auto piece_of_group = join_path("/", name_of_group);
        const auto group = open_object(root, "/", name_of_group, H5I_GROUP);
        attribute_names names;
        hsize_t position = 0;
        if (H5Aiterate2(group.get(), H5_INDEX_NAME, H5_ITER_INC, &position, collect_attribute_name, &names) < 0)
            fail(piece_of_group, unreadable("attribute list"), "readable parameter attributes");
        if (names.too_many)
            fail(piece_of_group, fmt::format("more than {} attributes", max_parameters), one_each);
        if (names.overlong)
            fail(piece_of_group, fmt::format("an attribute name longer than {} bytes", max_member_name_bytes),
                 "parameter names");
        std::map<std::string, double> parameters;
        for (const auto& name : names.names) {
            const auto piece = attribute_path(piece_of_group, name);
            const auto attr = open_attribute(group.get(), piece, name.c_str(), true, "a float64 scalar");
            parameters[name] = read_number(attr->get(), piece);
        }
        return parameters;
    }

    /// A dataset's values and, when asked for, its `@names` (nullopt when it has none).
    struct dataset_values {
        Eigen::MatrixXd values;
        std::optional<std::vector<std::string>> names;
    };

    /// Reads a float dataset of rank @p expected.rank into a rows x columns
    /// matrix (a vector: one column), checking what reading it safely needs
    /// (in this file, floating point, a simple dataspace of that rank, extents
    /// within @p limit) before the data is allocated and read. Its extents and
    /// values are validate_solution's to judge.
    dataset_values read_dataset(hid_t group, const std::string& group_path, const char* name, const shape& expected,
                                const std::array<hsize_t, 2>& limit, const std::array<const char*, 2>& limit_name,
                                bool with_names = false) const
    {
        const auto piece = join_path(group_path, name);
        const auto dataset = open_object(group, group_path, name, H5I_DATASET);
        check_storage(dataset.get(), piece);

        const hdf5_handle type(H5Dget_type(dataset.get()), H5Tclose);
        if (!type) fail(piece, unreadable("datatype"), "float64");
        const auto size = H5Tget_size(type.get());
        // NOTE: float32 converts exactly; other float widths (which only a
        // hand-made file has) are refused rather than trusted to a conversion.
        if (H5Tget_class(type.get()) != H5T_FLOAT || (size != 4 && size != 8))
            fail(piece, describe_type(type.get()), "float64");

        const hdf5_handle space(H5Dget_space(dataset.get()), H5Sclose);
        if (!space) fail(piece, unreadable("dataspace"), "a simple dataspace");
        const auto expected_text = fmt::format("rank {} {}", expected.rank, expected.notation);
        if (H5Sget_simple_extent_type(space.get()) != H5S_SIMPLE) fail(piece, "a scalar or empty dataspace", expected_text);
        const int rank = H5Sget_simple_extent_ndims(space.get());
        if (rank < 0 || rank > H5S_MAX_RANK) fail(piece, unreadable("dataspace"), expected_text);
        std::array<hsize_t, H5S_MAX_RANK> dims{};
        if (H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) fail(piece, unreadable("dataspace"), expected_text);
        if (rank != expected.rank) fail(piece, fmt::format("rank {} {}", rank, extents_text(rank, dims)), expected_text);
        for (int d = 0; d < rank; ++d) {
            if (dims[d] > limit[d])
                fail(piece, extents_text(rank, dims), fmt::format("at most {} {}", limit[d], limit_name[d]));
        }
        dataset_values out;
        if (with_names) {
            const auto text = read_string(dataset.get(), piece, "names", false, "comma-separated component names");
            if (text) out.names = split_names(*text);
        }

        const auto rows = static_cast<Eigen::Index>(dims[0]);
        const auto cols = rank > 1 ? static_cast<Eigen::Index>(dims[1]) : Eigen::Index{1};
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> data(rows, cols);
        if (data.size() > 0 && H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
            fail(piece, unreadable("data"), "readable float64 data");
        out.values = data;
        return out;
    }

    /// Data of the solution must live in this file.
    void check_storage(hid_t dataset, const std::string& piece) const
    {
        const hdf5_handle dcpl(H5Dget_create_plist(dataset), H5Pclose);
        if (!dcpl) fail(piece, unreadable("creation property list"), "a readable dataset");
        const H5D_layout_t layout = H5Pget_layout(dcpl.get());
        if (layout == H5D_VIRTUAL)
            fail(piece, "a virtual dataset (mapped from other datasets or files)", "data stored in this file");
        if (layout < 0) fail(piece, unreadable("layout"), "a readable dataset");
        const int external = H5Pget_external_count(dcpl.get());
        if (external != 0)
            fail(piece, external < 0 ? unreadable("external file list") : fmt::format("external storage in {} raw file(s)", external),
                 "data stored in this file");
    }

    phase read_phase(hid_t phases, std::size_t k) const
    {
        const auto name = std::to_string(k);
        const auto path = join_path("/phases", name);
        const auto group = open_object(phases, "/phases", name.c_str(), H5I_GROUP);
        const auto g = group.get();
        const std::array<hsize_t, 2> limit{static_cast<hsize_t>(m_limits.max_nodes),
                                           static_cast<hsize_t>(m_limits.max_components)};
        const std::array<const char*, 2> limit_name{"nodes (read_limits::max_nodes)",
                                                    "columns (read_limits::max_components)"};
        const auto member = [&](const char* member_name) { return has_link(g, join_path(path, member_name), member_name); };

        phase p;
        p.name = read_string(g, path, "name", false, "a string").value_or("");
        p.time = read_dataset(g, path, "time", shape{1, "(N)"}, limit, limit_name).values.col(0);
        auto states = read_dataset(g, path, "states", shape{2, "(N,nx)"}, limit, limit_name, true);
        p.states = std::move(states.values);
        p.names.states = std::move(states.names);
        auto controls = read_dataset(g, path, "controls", shape{2, "(N,nu)"}, limit, limit_name, true);
        p.controls = std::move(controls.values);
        p.names.controls = std::move(controls.names);
        if (member("costates")) {
            auto costates = read_dataset(g, path, "costates", shape{2, "(N,nx)"}, limit, limit_name, true);
            p.costates = std::move(costates.values);
            p.names.costates = std::move(costates.names);
        }
        if (member("hamiltonian"))
            p.hamiltonian = read_dataset(g, path, "hamiltonian", shape{1, "(N)"}, limit, limit_name).values.col(0);
        if (member("control_multipliers")) {
            auto multipliers = read_dataset(g, path, "control_multipliers", shape{2, "(N,nu)"}, limit, limit_name, true);
            p.control_multipliers = std::move(multipliers.values);
            p.names.control_multipliers = std::move(multipliers.names);
        }
        if (member("mesh")) p.mesh = read_mesh(g, path);
        return p;
    }

    /// `/phases/k/mesh` (a version 1 addition): `interval_start_nodes` (K)
    /// and `@points`. The indices are read as they are; their rules (the first
    /// 0, increasing, below N - 1) are validate_solution's.
    phase_mesh read_mesh(hid_t phase_group, const std::string& phase_path) const
    {
        const auto path = join_path(phase_path, "mesh");
        const auto group = open_object(phase_group, phase_path, "mesh", H5I_GROUP);
        phase_mesh mesh;
        const auto points = *read_string(group.get(), path, "points", true, "'lgl', 'lgr', 'lg', 'cgl' or 'other'");
        mesh.points = parse_mesh_points(points, m_path + ": " + attribute_path(path, "points"));

        const char* name = "interval_start_nodes";
        const auto piece = join_path(path, name);
        const char* expected = "rank 1 (K) integers";
        const auto dataset = open_object(group.get(), path, name, H5I_DATASET);
        check_storage(dataset.get(), piece);
        const hdf5_handle type(H5Dget_type(dataset.get()), H5Tclose);
        if (!type) fail(piece, unreadable("datatype"), expected);
        const auto cls = H5Tget_class(type.get());
        // NOTE: integers, as the format says; a float type is read too when
        // every value is a whole number, because MATLAB's h5create writes
        // double unless told otherwise.
        if (cls != H5T_INTEGER && cls != H5T_FLOAT) fail(piece, describe_type(type.get()), expected);
        const hdf5_handle space(H5Dget_space(dataset.get()), H5Sclose);
        if (!space || H5Sget_simple_extent_type(space.get()) != H5S_SIMPLE)
            fail(piece, "a scalar, empty or unreadable dataspace", expected);
        const int rank = H5Sget_simple_extent_ndims(space.get());
        std::array<hsize_t, H5S_MAX_RANK> dims{};
        if (rank < 0 || rank > H5S_MAX_RANK || H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0)
            fail(piece, unreadable("dataspace"), expected);
        if (rank != 1) fail(piece, fmt::format("rank {} {}", rank, extents_text(rank, dims)), expected);
        if (dims[0] > static_cast<hsize_t>(m_limits.max_nodes))
            fail(piece, extents_text(rank, dims),
                 fmt::format("at most {} entries (read_limits::max_nodes)", m_limits.max_nodes));
        const auto k = static_cast<std::size_t>(dims[0]);
        if (cls == H5T_INTEGER) {
            std::vector<long long> values(k);
            if (k > 0 && H5Dread(dataset.get(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
                fail(piece, unreadable("data"), "readable integers");
            mesh.interval_start_nodes.assign(values.begin(), values.end());
            return mesh;
        }
        std::vector<double> values(k);
        if (k > 0 && H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
            fail(piece, unreadable("data"), "readable numbers");
        for (std::size_t j = 0; j < k; ++j) {
            // NOTE: 2^53 bounds the whole numbers a double holds exactly, far above max_nodes.
            if (!(std::abs(values[j]) < 9.007199254740992e15) || values[j] != std::floor(values[j]))
                fail(fmt::format("{}[{}]", piece, j), fmt::format("{}", values[j]), "a whole node index");
            mesh.interval_start_nodes.push_back(static_cast<Eigen::Index>(values[j]));
        }
        return mesh;
    }

    /// Every knot group the file holds; that there are P - 1 is validate_solution's rule.
    void read_knots(hid_t root, solution& sol) const
    {
        if (!has_link(root, "/knots", "knots")) return;
        const auto knots = open_object(root, "/", "knots", H5I_GROUP);
        const auto names = members(knots.get(), "/knots", static_cast<hsize_t>(m_limits.max_phases), "max_phases");
        check_contiguous(names, "/knots", "knot");
        const std::array<hsize_t, 2> limit{static_cast<hsize_t>(m_limits.max_components), 0};
        const std::array<const char*, 2> limit_name{"entries (read_limits::max_components)", ""};
        for (std::size_t k = 0; k < names.size(); ++k) {
            const auto name = std::to_string(k);
            const auto path = join_path("/knots", name);
            const auto group = open_object(knots.get(), "/knots", name.c_str(), H5I_GROUP);
            knot kn;
            const auto kind_text =
                *read_string(group.get(), path, "kind", true, "'continuous', 'swingby', 'impulse' or 'stay'");
            kn.kind = parse_knot_kind(kind_text, m_path + ": " + attribute_path(path, "kind"));
            kn.body = read_string(group.get(), path, "body", false, "a string").value_or("");
            if (has_link(group.get(), join_path(path, "delta_v"), "delta_v"))
                kn.delta_v = read_dataset(group.get(), path, "delta_v", shape{1, "(nx)"}, limit, limit_name).values.col(0);
            sol.knots.push_back(std::move(kn));
        }
    }
};

// NOTE: a message from the child is our own text, but it crossed a process
// boundary from a process HDF5 may have corrupted; it is cut to a sane length.
constexpr std::size_t max_message_bytes = 4096;

} // namespace

namespace detail {

bool recognises_hdf5(const std::string& path)
{
    // NOTE: the HDF5 signature, at byte 0 or (a user block before it) at 512,
    // 1024, 2048, ... (the HDF5 specification, "Format Signature"). Read with
    // plain POSIX calls: HDF5 itself is what may crash on a hostile file.
    static constexpr unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    bool found = false;
    unsigned char bytes[8];
    for (off_t at = 0; !found && at < (off_t{1} << 30); at = at == 0 ? 512 : 2 * at) {
        if (::pread(fd, bytes, sizeof bytes, at) != static_cast<ssize_t>(sizeof bytes)) break;
        found = std::equal(bytes, bytes + sizeof bytes, signature);
    }
    ::close(fd);
    return found;
}

solution read_hdf5(const std::string& path, const read_limits& limits, const problem_statement& /*problem*/)
{
    return file_reader(path, limits).read();
}

solution read_hdf5_image(std::string_view image, const std::string& name, const read_limits& limits)
{
    return file_reader(name, image, limits).read();
}

} // namespace detail

namespace {

constexpr const char* how_to_state_a_problem =
    "--case CASE.json, or --model ID --parameter NAME=VALUE ... --cost minimum-time|mayer";

/// In the parent, before any reading: a file that does not state its problem
/// needs a complete one (a known model with its parameters, a cost); a file
/// that states its own is not given one on the command line.
void check_problem(const std::string& path, const detail::raw_reader& reader, const problem_statement& problem)
{
    if (reader.states_problem) {
        if (problem.from_command_line &&
            (!problem.model.empty() || problem.cost || !problem.parameters.empty() || !problem.static_names.empty()))
            throw_input_error(fmt::format("{}: --model/--parameter/--cost/--static-names", path),
                              "them given for a file that states its own model, parameters and cost (format version 1)",
                              "them only for a MAT or CSV file, which lacks them");
        return;
    }
    if (problem.model.empty())
        throw_input_error(fmt::format("{}: the model", path),
                          fmt::format("a {} file ({}), which does not state its model, parameters or cost, and none given",
                                      reader.format, reader.description),
                          fmt::format("them from {}", how_to_state_a_problem));
    if (!problem.cost)
        throw_input_error(fmt::format("{}: the cost", path), fmt::format("none given ({})", problem.origin),
                          "--cost minimum-time|mayer, or a case file's \"cost\"");
    try {
        (void)make_model(problem.model, problem.parameters);
    } catch (const input_error& e) {
        throw input_error(fmt::format("{}: {}: {}; expected them from {}", path, problem.origin, e.what(),
                                      how_to_state_a_problem));
    }
}

/// A file that does not state its problem gets @p problem's, and its knots
/// (continuous where no kind is given).
void complete(solution& sol, const detail::raw_reader& reader, const problem_statement& problem)
{
    if (reader.states_problem) return;
    sol.model = problem.model;
    sol.parameters = problem.parameters;
    sol.cost = *problem.cost;
    const std::size_t junctions = sol.phases.empty() ? 0 : sol.phases.size() - 1;
    if (!problem.knots.empty() && problem.knots.size() != junctions)
        throw_input_error(fmt::format("{}: {}: the knot kinds", sol.source, problem.origin),
                          fmt::format("{} kind(s)", problem.knots.size()),
                          fmt::format("{}, one per junction of the file's {} phase(s)", junctions, sol.phases.size()));
    sol.knots.assign(junctions, knot{});
    for (std::size_t k = 0; k < problem.knots.size(); ++k) sol.knots[k].kind = problem.knots[k];
    // NOTE: only an unnamed vector is renamed; a file with no static parameters
    // keeps none (a case's events that need them say so when they bind).
    if (problem.static_names.empty() || sol.static_parameters.empty()) return;
    if (sol.static_parameters.size() != problem.static_names.size())
        throw_input_error(fmt::format("{}: {}: the static parameter names", sol.source, problem.origin),
                          fmt::format("{} name(s) ({})", problem.static_names.size(), fmt::join(problem.static_names, ", ")),
                          fmt::format("{}, one per entry of the file's static parameter vector",
                                      sol.static_parameters.size()));
    std::map<std::string, double> named;
    for (std::size_t i = 0; i < problem.static_names.size(); ++i) {
        const auto it = sol.static_parameters.find(fmt::format("parameter_{}", i + 1));
        if (it == sol.static_parameters.end())
            throw_input_error(fmt::format("{}: the static parameters", sol.source),
                              "names other than parameter_1 .. parameter_n", "an unnamed vector to name");
        if (!named.emplace(problem.static_names[i], it->second).second)
            throw_input_error(fmt::format("{}: {}: the static parameter names", sol.source, problem.origin),
                              fmt::format("'{}' twice", problem.static_names[i]), "each name once");
    }
    sol.static_parameters = std::move(named);
}

} // namespace

std::string solution_format(const std::string& path)
{
    return detail::reader_for(path).format;
}

solution read_solution_in_process(const std::string& path, const read_limits& limits)
{
    return read_solution_in_process(path, limits, problem_statement{});
}

solution read_solution_in_process(const std::string& path, const read_limits& limits, const problem_statement& problem)
{
    const detail::raw_reader& reader = detail::reader_for(path);
    check_problem(path, reader, problem);
    solution sol = reader.read(path, limits, problem);
    sol.source = path;
    complete(sol, reader, problem);
    validate_solution(sol);
    return sol;
}

solution read_solution(const std::string& path, const read_limits& limits)
{
    return read_solution(path, limits, problem_statement{});
}

namespace {

detail::sandbox_limits sandbox_of(const read_limits& limits)
{
    return {limits.timeout_seconds, limits.memory_bytes, limits.memory_bytes};
}

/// What the reader process sent, as read_solution returns it: decoded,
/// completed and validated in this process, or the input_error it stands for.
solution finish_read(const std::string& path, const detail::raw_reader& reader, const problem_statement& problem,
                     const read_limits& limits, detail::child_result result)
{
    switch (result.status) {
    case detail::child_result::kind::ok: {
        solution sol;
        try {
            sol = detail::decode_solution(result.payload, limits);
        } catch (const std::invalid_argument& e) {
            throw input_error(fmt::format("{}: the reader process sent a malformed result ({})", path, e.what()));
        }
        sol.source = path;
        complete(sol, reader, problem);
        validate_solution(sol);
        return sol;
    }
    case detail::child_result::kind::input_error:
        if (result.payload.size() > max_message_bytes) result.payload.resize(max_message_bytes);
        throw input_error(result.payload);
    case detail::child_result::kind::failure:
        break;
    }
    if (result.payload.size() > max_message_bytes) result.payload.resize(max_message_bytes);
    // NOTE: named by the library that reads the format, as the HDF5 message always was.
    const char* library = reader.format == "hdf5" ? "HDF5" : reader.format == "mat" ? "matio" : "the CSV reader";
    throw input_error(fmt::format("{}: {} {} while reading the file; expected a well-formed solution file", path,
                                  library, result.payload));
}

} // namespace

solution read_solution(const std::string& path, const read_limits& limits, const problem_statement& problem)
{
    check_readable_file(path);
    // NOTE: the child only reads (HDF5 or matio is what may crash or hang); the
    // parent validates what it decoded, so the rules are applied by the process
    // that returns the solution, to the very numbers it returns.
    const detail::raw_reader& reader = detail::reader_for(path);
    check_problem(path, reader, problem);
    return finish_read(path, reader, problem, limits,
                       detail::run_sandboxed([&] { return detail::encode_solution(reader.read(path, limits, problem)); },
                                             sandbox_of(limits)));
}

struct solution_reader_process::impl {
    read_limits limits;
    problem_statement problem;
    detail::sandbox_supervisor worker;

    impl(const read_limits& l, const problem_statement& p, reader_reuse reuse)
        : limits(l), problem(p),
          // NOTE: the supervisor was forked with its own copies of the limits and
          // the problem, and its children with theirs; a request is only the path.
          worker([this](const std::string& path) {
              return detail::encode_solution(detail::reader_for(path).read(path, limits, problem));
          }, sandbox_of(l), reuse == reader_reuse::kept ? detail::child_reuse::kept : detail::child_reuse::fresh_per_request)
    {
    }
};

solution_reader_process::solution_reader_process(const read_limits& limits, const problem_statement& problem,
                                                 reader_reuse reuse)
    : m_impl(std::make_unique<impl>(limits, problem, reuse))
{
}

solution_reader_process::~solution_reader_process() = default;

solution solution_reader_process::read(const std::string& path)
{
    check_readable_file(path);
    const detail::raw_reader& reader = detail::reader_for(path);
    check_problem(path, reader, m_impl->problem);
    return finish_read(path, reader, m_impl->problem, m_impl->limits, m_impl->worker.run(path));
}

void solution_reader_process::start_process() { m_impl->worker.start_now(); }

std::size_t solution_reader_process::processes_started() const
{
    return m_impl->worker.children_started();
}

} // namespace ocpaudit
