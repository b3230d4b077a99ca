// The MAT-file reader (matio: versions 5/6/7 and 7.3), for the two layouts
// recognised by their variable names:
//
// - GPOPS-II: `output.result.solution.phase(p)` with `time` (N x 1), `state`
//   (N x nx), `control` (N x nu), optional `costate` (N x nx); each phase a
//   phase. The hp mesh, where present, from `output.result.setup.mesh.phase(p)`
//   or else `output.meshhistory(end).mesh.phase(p)`: `colpoints` (1 x K, the
//   collocation points per interval) and `fraction` (1 x K). GPOPS-II
//   collocates at Legendre-Gauss-Radau points and lists each interval's points
//   with the final point once, so N = sum(colpoints) + 1 and interval j starts
//   at node sum(colpoints(1:j-1)): points `lgr`.
// - DIDO: `primal.nodes` (1 x N), `primal.states` (nx x N, one row per
//   state), `primal.controls` (nu x N), optional `dual.dynamics` (nx x N, the
//   costates) and `dual.Hamiltonian` (1 x N); a 1 x P struct array `primal`
//   (and `dual`) gives P phases.
//
// Neither names its columns: they are taken in the model's order (the
// problem_statement's model, checked by the parent). The reader checks what
// it can name in the file's own terms (the variable, found versus expected
// shape, a non-finite entry with its MATLAB indices); the rest is
// validate_solution's, in the parent. Sizes are checked on the variables'
// headers (Mat_VarReadInfo) before any data is read.

#include "raw_readers.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <matio.h>
#include <zlib.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit::detail {

namespace {

// NOTE: bounds on the variable tree that read_limits does not cover; a real
// GPOPS-II `output` has a few hundred fields a few levels deep.
constexpr int max_depth = 32;
constexpr std::size_t max_fields = 100'000;
constexpr std::size_t max_variables = 4096;

struct mat_closer {
    void operator()(mat_t* m) const { Mat_Close(m); }
};
struct var_closer {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using mat_ptr = std::unique_ptr<mat_t, mat_closer>;
using var_ptr = std::unique_ptr<matvar_t, var_closer>;

void quiet_log(int /*level*/, char* /*message*/) {}

const char* class_name(matio_classes c)
{
    switch (c) {
    case MAT_C_CELL: return "a cell array";
    case MAT_C_STRUCT: return "a struct";
    case MAT_C_OBJECT: return "an object";
    case MAT_C_CHAR: return "a char array";
    case MAT_C_SPARSE: return "a sparse matrix";
    case MAT_C_DOUBLE: return "a double array";
    case MAT_C_SINGLE: return "a single array";
    case MAT_C_INT8: case MAT_C_UINT8: case MAT_C_INT16: case MAT_C_UINT16:
    case MAT_C_INT32: case MAT_C_UINT32: case MAT_C_INT64: case MAT_C_UINT64: return "an integer array";
    case MAT_C_FUNCTION: return "a function handle";
    default: return "an empty or unknown class";
    }
}

std::string dims_text(const matvar_t* v)
{
    std::vector<std::size_t> d(v->dims, v->dims + v->rank);
    return fmt::format("{}", fmt::join(d, " x "));
}

std::size_t numel(const matvar_t* v)
{
    std::size_t n = 1;
    for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
    return n;
}

std::vector<std::string> field_names(const matvar_t* v)
{
    std::vector<std::string> names;
    if (v->class_type != MAT_C_STRUCT) return names;
    const unsigned n = Mat_VarGetNumberOfFields(const_cast<matvar_t*>(v));
    char* const* list = Mat_VarGetStructFieldnames(v);
    for (unsigned i = 0; i < n && list != nullptr; ++i) names.emplace_back(list[i] != nullptr ? list[i] : "");
    return names;
}

// NOTE: a MAT-file of version 5 to 7.3 opens with a 116-byte text header
// "MATLAB 5.0 MAT-file" or "MATLAB 7.3 MAT-file" (MathWorks, "MAT-File
// Format", level 5; a 7.3 file is HDF5 behind this 512-byte user block).
// Version 4 files have no signature and are not read. The header's 128 bytes
// (text, subsystem offset, version, endian) must all be there.
constexpr std::size_t mat_header_bytes = 128;

/// The file's MAT header, or "" when it is shorter.
std::string mat_header(const std::string& path)
{
    std::string head = file_head(path, mat_header_bytes);
    return head.size() == mat_header_bytes ? head : std::string();
}
bool is_level5_header(const std::string& head) { return head.rfind("MATLAB 5.0 MAT-file", 0) == 0; }
bool is_v73_header(const std::string& head) { return head.rfind("MATLAB 7.3 MAT-file", 0) == 0; }
bool is_level5(const std::string& path) { return is_level5_header(mat_header(path)); }

constexpr std::uint32_t mi_compressed = 15;

/// The zlib stream of a compressed element (what save -v7 writes) must inflate
/// to its end with its Adler-32 checksum right. NOTE: matio stops inflating
/// once it has the bytes it wants and never reaches the checksum, so a damaged
/// stream would otherwise give whatever numbers it inflates to.
void check_zlib_stream(const std::string& path, std::ifstream& in, std::uint64_t bytes, std::size_t element,
                       std::uint64_t at)
{
    z_stream z{};
    if (inflateInit(&z) != Z_OK) throw std::runtime_error("zlib: inflateInit failed");
    const std::unique_ptr<z_stream, int (*)(z_stream*)> owner(&z, inflateEnd);
    std::vector<unsigned char> input(64 * 1024), output(256 * 1024);
    int status = Z_OK;
    while (bytes > 0 && status == Z_OK) {
        const auto chunk = static_cast<std::size_t>(std::min<std::uint64_t>(bytes, input.size()));
        if (!in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(chunk))) break;
        bytes -= chunk;
        z.next_in = input.data();
        z.avail_in = static_cast<uInt>(chunk);
        do {
            z.next_out = output.data();
            z.avail_out = static_cast<uInt>(output.size());
            status = inflate(&z, Z_NO_FLUSH);
        } while (status == Z_OK && z.avail_out == 0);
        if (status == Z_BUF_ERROR) status = Z_OK; // NOTE: only "needs more input" here.
    }
    if (status != Z_STREAM_END || bytes > 0 || z.avail_in > 0)
        throw_input_error(path,
                          fmt::format("compressed element {} (at byte {}) whose zlib stream {}", element, at,
                                      status == Z_DATA_ERROR ? fmt::format("is damaged ({})", z.msg != nullptr ? z.msg : "data error")
                                      : status == Z_STREAM_END ? std::string("ends before the element")
                                                               : std::string("does not end (is it truncated?)")),
                          "a complete, undamaged MAT-file");
}

/// A level 5 MAT-file (versions 5 to 7) whose top-level elements all end
/// within the file: each is a tag (type, byte count) and its bytes, from byte
/// 128 on (MathWorks, "MAT-File Format", Data Element Format). Read with plain
/// I/O, because matio reads a truncated element's data short without saying so.
/// @throws input_error naming the element that runs past the end.
void check_level5_complete(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::uint64_t>(in.tellg());
    char endian[2] = {};
    in.seekg(126);
    in.read(endian, 2);
    const bool swap = endian[0] == 'M' && endian[1] == 'I';
    const auto word = [&](const unsigned char* b) {
        return swap ? (std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) | (std::uint32_t{b[2]} << 8) | b[3]
                    : (std::uint32_t{b[3]} << 24) | (std::uint32_t{b[2]} << 16) | (std::uint32_t{b[1]} << 8) | b[0];
    };
    std::uint64_t at = 128;
    for (std::size_t element = 1; at < size; ++element) {
        unsigned char tag[8] = {};
        in.seekg(static_cast<std::streamoff>(at));
        if (size - at < 8 || !in.read(reinterpret_cast<char*>(tag), 8))
            throw_input_error(path, fmt::format("{} byte(s) after element {}, too few for a tag", size - at, element - 1),
                              "a complete MAT-file (is it truncated?)");
        const std::uint64_t bytes = word(tag + 4);
        if (bytes > size - at - 8)
            throw_input_error(path, fmt::format("top-level element {} (at byte {}) declaring {} bytes where {} remain",
                                                element, at, bytes, size - at - 8),
                              "a complete MAT-file (is it truncated?)");
        if (word(tag) == mi_compressed) check_zlib_stream(path, in, bytes, element, at);
        at += 8 + bytes;
    }
}

class mat_file {
public:
    mat_file(std::string path, const read_limits& limits, const problem_statement& problem)
        : m_path(std::move(path)), m_limits(limits), m_model(make_model(problem.model, problem.parameters))
    {
    }

    solution read()
    {
        Mat_LogInitFunc("ocpaudit", quiet_log);
        if (is_level5(m_path)) check_level5_complete(m_path);
        m_mat.reset(Mat_Open(m_path.c_str(), MAT_ACC_RDONLY));
        if (!m_mat) throw_input_error(m_path, "a file matio cannot open", "a MAT-file of version 5, 6, 7 or 7.3");
        const auto version = Mat_GetVersion(m_mat.get());
        m_version = version == MAT_FT_MAT73 ? "7.3" : version == MAT_FT_MAT5 ? "5/6/7" : "4";

        const auto names = variable_names();
        const auto has = [&](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
        solution sol;
        sol.source = m_path;
        if (has("output")) {
            read_gpops(sol);
        } else if (has("primal")) {
            read_dido(sol);
        } else {
            throw_input_error(m_path, names.empty() ? std::string("no variables matio can read (a damaged or truncated file?)")
                                                    : fmt::format("the variables {}", fmt::join(names, ", ")),
                              "GPOPS-II's 'output' (output.result.solution.phase(p).time, .state, .control) or "
                              "DIDO's 'primal' (primal.nodes, primal.states, primal.controls)");
        }
        return sol;
    }

private:
    std::string m_path;
    read_limits m_limits;
    std::unique_ptr<model> m_model;
    mat_ptr m_mat;
    std::string m_version;

    [[noreturn]] void fail(const std::string& piece, const std::string& found, const std::string& expected) const
    {
        throw_input_error(m_path + ": " + piece, found, expected);
    }

    std::vector<std::string> variable_names()
    {
        std::vector<std::string> names;
        Mat_Rewind(m_mat.get());
        while (const var_ptr v{Mat_VarReadNextInfo(m_mat.get())}) {
            if (names.size() == max_variables)
                fail("the variables", fmt::format("more than {}", max_variables), "a solver's output variables");
            names.emplace_back(v->name != nullptr ? v->name : "");
        }
        return names;
    }

    /// The whole variable, after its header tree has been checked against the limits.
    var_ptr read_variable(const char* name)
    {
        const var_ptr info{Mat_VarReadInfo(m_mat.get(), name)};
        if (!info) fail(name, "a variable matio cannot read", "a readable struct");
        std::size_t fields = 0;
        check_sizes(info.get(), name, 0, fields);
        var_ptr v{Mat_VarRead(m_mat.get(), name)};
        if (!v) fail(name, "a variable matio cannot read", "a readable struct of double arrays");
        return v;
    }

    /// Every array in the tree within the limits, before any data is read:
    /// a declared (10^9, 4) costs nothing.
    void check_sizes(matvar_t* v, const std::string& piece, int depth, std::size_t& fields) const
    {
        if (depth > max_depth) fail(piece, fmt::format("structs nested deeper than {}", max_depth), "a solver's output");
        if (v->rank < 0 || v->rank > 32 || (v->rank > 0 && v->dims == nullptr))
            fail(piece, fmt::format("rank {}", v->rank), "a readable array");
        if (v->class_type == MAT_C_STRUCT) {
            const auto names = field_names(v);
            const auto n = numel(v);
            if (n > static_cast<std::size_t>(m_limits.max_phases) || n * names.size() > max_fields)
                fail(piece, fmt::format("a {} struct array of {} fields", dims_text(v), names.size()),
                     fmt::format("at most {} elements (read_limits::max_phases) and {} fields", m_limits.max_phases,
                                 max_fields));
            fields += n * names.size();
            if (fields > max_fields) fail(piece, fmt::format("more than {} struct fields in all", max_fields), "a solver's output");
            for (std::size_t i = 0; i < n; ++i)
                for (const auto& f : names) {
                    matvar_t* child = Mat_VarGetStructFieldByName(v, f.c_str(), i);
                    if (child != nullptr)
                        check_sizes(child, n == 1 ? piece + "." + f : fmt::format("{}({}).{}", piece, i + 1, f), depth + 1,
                                    fields);
                }
            return;
        }
        const auto limit = static_cast<std::size_t>(m_limits.max_nodes);
        for (int d = 0; d < v->rank; ++d) {
            if (v->dims[d] > limit)
                fail(piece, fmt::format("({})", fmt::join(std::vector<std::size_t>(v->dims, v->dims + v->rank), ",")),
                     fmt::format("at most {} in each dimension (read_limits::max_nodes)", limit));
        }
        if (v->rank >= 2 && v->dims[0] > 0 &&
            v->dims[1] > limit * static_cast<std::size_t>(m_limits.max_components) / v->dims[0])
            fail(piece, dims_text(v), fmt::format("at most {} x {} (read_limits::max_nodes, max_components)",
                                                  m_limits.max_nodes, m_limits.max_components));
    }

    /// Field @p name of element @p index (0-based) of the struct @p v.
    matvar_t* field(matvar_t* v, const std::string& piece, const char* name, std::size_t index, const char* expected,
                    bool required = true) const
    {
        if (v->class_type != MAT_C_STRUCT)
            fail(piece, fmt::format("{} ({})", class_name(v->class_type), dims_text(v)),
                 fmt::format("a struct with a field '{}'", name));
        matvar_t* f = Mat_VarGetStructFieldByName(v, name, index);
        if (f == nullptr && required) {
            const auto names = field_names(v);
            const bool listed = std::find(names.begin(), names.end(), name) != names.end();
            fail(fmt::format("{}.{}", piece, name),
                 listed ? std::string("a field matio could not read (a damaged or truncated file?)")
                        : fmt::format("nothing (the fields: {})", fmt::join(names, ", ")),
                 expected);
        }
        return f;
    }

    /// A real double (or single) matrix, copied column-major as MATLAB holds it;
    /// each entry finite (named by its MATLAB indices, 1-based).
    Eigen::MatrixXd matrix(const matvar_t* v, const std::string& piece, const std::string& expected) const
    {
        if ((v->class_type != MAT_C_DOUBLE && v->class_type != MAT_C_SINGLE) || v->isComplex || v->rank != 2)
            fail(piece, fmt::format("{}{} ({})", v->isComplex ? "complex " : "", class_name(v->class_type), dims_text(v)),
                 expected);
        const auto rows = static_cast<Eigen::Index>(v->dims[0]);
        const auto cols = static_cast<Eigen::Index>(v->dims[1]);
        Eigen::MatrixXd m(rows, cols);
        if (m.size() > 0 && v->data == nullptr) fail(piece, "an array without data", expected);
        if (v->class_type == MAT_C_DOUBLE) {
            if (m.size() > 0) std::memcpy(m.data(), v->data, static_cast<std::size_t>(m.size()) * sizeof(double));
        } else {
            m = Eigen::Map<const Eigen::MatrixXf>(static_cast<const float*>(v->data), rows, cols).cast<double>();
        }
        for (Eigen::Index j = 0; j < cols; ++j)
            for (Eigen::Index i = 0; i < rows; ++i)
                if (!std::isfinite(m(i, j))) fail(fmt::format("{}({},{})", piece, i + 1, j + 1), fmt::format("{}", m(i, j)), "a finite number");
        return m;
    }

    /// A vector, N x 1 or 1 x N.
    Eigen::VectorXd vector(const matvar_t* v, const std::string& piece, const std::string& expected) const
    {
        const auto m = matrix(v, piece, expected);
        if (m.rows() != 1 && m.cols() != 1) fail(piece, dims_text(v), expected);
        return m.reshaped();
    }

    /// A matrix of @p rows x @p cols, named for the message by its layout @p notation.
    void check_shape(const Eigen::MatrixXd& m, const std::string& piece, Eigen::Index rows, Eigen::Index cols,
                     const std::string& notation, const std::string& why) const
    {
        if (m.rows() != rows || m.cols() != cols)
            fail(piece, fmt::format("{} x {}", m.rows(), m.cols()), fmt::format("{} x {} ({}, {})", rows, cols, notation, why));
    }

    [[nodiscard]] std::string states_text() const { return fmt::format("{}", fmt::join(m_model->state_names(), ", ")); }
    [[nodiscard]] std::string controls_text() const { return fmt::format("{}", fmt::join(m_model->control_names(), ", ")); }

    void name_columns(phase& p) const
    {
        p.names.states = m_model->state_names();
        p.names.controls = m_model->control_names();
        if (p.costates) p.names.costates = m_model->costate_names();
    }

    void read_gpops(solution& sol)
    {
        sol.producer = fmt::format("GPOPS-II output (MAT-file {})", m_version);
        const auto output = read_variable("output");
        std::string piece = "output";
        const char* sol_expected = "GPOPS-II's output.result.solution.phase(p), a struct array with time, state and control";
        matvar_t* result = field(output.get(), piece, "result", 0, sol_expected);
        matvar_t* solution_var = field(result, piece + ".result", "solution", 0, sol_expected);
        const std::string phases_piece = "output.result.solution.phase";
        matvar_t* phases = field(solution_var, "output.result.solution", "phase", 0, sol_expected);
        if (phases->class_type != MAT_C_STRUCT)
            fail(phases_piece, fmt::format("{} ({})", class_name(phases->class_type), dims_text(phases)), sol_expected);
        const auto count = numel(phases);
        if (count == 0) fail(phases_piece, "an empty struct array", "at least one phase");

        const auto nx = m_model->nx();
        const auto nu = m_model->nu();
        for (std::size_t k = 0; k < count; ++k) {
            const auto at = fmt::format("{}({})", phases_piece, k + 1);
            phase p;
            const auto time_expected = std::string("an N x 1 double vector of the phase's times");
            p.time = vector(field(phases, phases_piece, "time", k, time_expected.c_str()), at + ".time", time_expected);
            const auto n = p.time.size();
            const auto state_expected = fmt::format("an N x nx double matrix, one column per state of {} ({})", m_model->id(), states_text());
            p.states = matrix(field(phases, at, "state", k, state_expected.c_str()), at + ".state", state_expected);
            check_shape(p.states, at + ".state", n, nx, "N x nx", fmt::format("one row per time, one column per state: {}", states_text()));
            const auto control_expected = fmt::format("an N x nu double matrix, one column per control of {} ({})", m_model->id(), controls_text());
            p.controls = matrix(field(phases, at, "control", k, control_expected.c_str()), at + ".control", control_expected);
            check_shape(p.controls, at + ".control", n, nu, "N x nu", fmt::format("one row per time, one column per control: {}", controls_text()));
            if (matvar_t* c = field(phases, at, "costate", k, "", false); c != nullptr && numel(c) > 0) {
                const auto costate_expected = std::string("an N x nx double matrix of the costates at the times");
                p.costates = matrix(c, at + ".costate", costate_expected);
                check_shape(*p.costates, at + ".costate", n, nx, "N x nx", "one row per time, one column per state's costate");
            }
            name_columns(p);
            sol.phases.push_back(std::move(p));
        }
        read_gpops_static_parameters(solution_var, sol);
        read_gpops_mesh(output.get(), result, sol);
    }

    /// GPOPS-II's static parameters (optional output.result.solution.parameter,
    /// a 1 x np vector, unnamed): parameter_1 ... parameter_np, MATLAB's 1-based
    /// indices, so a case's events can name them.
    void read_gpops_static_parameters(matvar_t* solution_var, solution& sol) const
    {
        matvar_t* v = field(solution_var, "output.result.solution", "parameter", 0, "", false);
        if (v == nullptr || numel(v) == 0) return;
        const std::string piece = "output.result.solution.parameter";
        const auto values = vector(v, piece, "a 1 x np double vector of the static parameters");
        for (Eigen::Index i = 0; i < values.size(); ++i)
            sol.static_parameters[fmt::format("parameter_{}", i + 1)] = values(i);
    }

    /// The mesh of each phase, where the file has one.
    void read_gpops_mesh(matvar_t* output, matvar_t* result, solution& sol) const
    {
        matvar_t* mesh = nullptr;
        std::string piece;
        if (matvar_t* setup = field(result, "output.result", "setup", 0, "", false); setup != nullptr && setup->class_type == MAT_C_STRUCT)
            if ((mesh = field(setup, "output.result.setup", "mesh", 0, "", false)) != nullptr) piece = "output.result.setup.mesh";
        if (mesh == nullptr) {
            matvar_t* history = field(output, "output", "meshhistory", 0, "", false);
            if (history != nullptr && history->class_type == MAT_C_STRUCT && numel(history) > 0) {
                const auto last = numel(history) - 1;
                if ((mesh = field(history, "output.meshhistory", "mesh", last, "", false)) != nullptr)
                    piece = fmt::format("output.meshhistory({}).mesh", last + 1);
            }
        }
        if (mesh == nullptr) return;
        const char* expected = "a struct array phase(p) with fraction and colpoints, one element per phase";
        matvar_t* phases = field(mesh, piece, "phase", 0, expected);
        piece += ".phase";
        if (phases->class_type != MAT_C_STRUCT || numel(phases) != sol.phases.size())
            fail(piece, fmt::format("{} ({})", class_name(phases->class_type), dims_text(phases)),
                 fmt::format("1 x {} struct array (one element per phase of output.result.solution.phase)", sol.phases.size()));
        for (std::size_t k = 0; k < sol.phases.size(); ++k) {
            const auto at = fmt::format("{}({})", piece, k + 1);
            const char* points_expected = "a 1 x K double vector: the collocation points of each mesh interval";
            const auto colpoints = vector(field(phases, piece, "colpoints", k, points_expected), at + ".colpoints", points_expected);
            const char* fraction_expected = "a 1 x K double vector: each mesh interval's fraction of the phase";
            const auto fraction = vector(field(phases, piece, "fraction", k, fraction_expected), at + ".fraction", fraction_expected);
            if (fraction.size() != colpoints.size())
                fail(at + ".fraction", fmt::format("{} entries", fraction.size()),
                     fmt::format("{}, one per entry of colpoints", colpoints.size()));
            phase_mesh m;
            m.points = mesh_points::lgr;
            Eigen::Index start = 0;
            for (Eigen::Index j = 0; j < colpoints.size(); ++j) {
                const double c = colpoints(j);
                if (!(c >= 1 && c <= static_cast<double>(m_limits.max_nodes) && c == std::floor(c)))
                    fail(fmt::format("{}.colpoints({})", at, j + 1), fmt::format("{}", c), "a whole number of points, at least 1");
                m.interval_start_nodes.push_back(start);
                start += static_cast<Eigen::Index>(c);
            }
            const auto n = sol.phases[k].nodes();
            if (start + 1 != n)
                fail(at + ".colpoints", fmt::format("{} collocation points in all", start),
                     fmt::format("{} (N - 1 for the {} times of output.result.solution.phase({}): each interval's "
                                 "Radau points, the phase's final point once)", n - 1, n, k + 1));
            sol.phases[k].mesh = std::move(m);
        }
    }

    void read_dido(solution& sol)
    {
        sol.producer = fmt::format("DIDO output (MAT-file {})", m_version);
        const auto primal = read_variable("primal");
        var_ptr dual;
        {
            Mat_Rewind(m_mat.get());
            const var_ptr info{Mat_VarReadInfo(m_mat.get(), "dual")};
            if (info) dual = read_variable("dual");
        }
        if (primal->class_type != MAT_C_STRUCT)
            fail("primal", fmt::format("{} ({})", class_name(primal->class_type), dims_text(primal.get())),
                 "DIDO's primal struct with nodes, states and controls");
        const auto count = numel(primal.get());
        if (count == 0) fail("primal", "an empty struct array", "at least one phase");
        if (dual && (dual->class_type != MAT_C_STRUCT || numel(dual.get()) != count))
            fail("dual", fmt::format("{} ({})", class_name(dual->class_type), dims_text(dual.get())),
                 fmt::format("a struct like primal's ({})", dims_text(primal.get())));
        const auto nx = m_model->nx();
        const auto nu = m_model->nu();
        for (std::size_t k = 0; k < count; ++k) {
            const auto name = [&](const char* var) { return count == 1 ? std::string(var) : fmt::format("{}({})", var, k + 1); };
            const auto at = name("primal");
            phase p;
            const char* nodes_expected = "a 1 x N double vector of the node times";
            p.time = vector(field(primal.get(), "primal", "nodes", k, nodes_expected), at + ".nodes", nodes_expected);
            const auto n = p.time.size();
            const auto states_expected = fmt::format("an nx x N double matrix, one row per state of {} ({})", m_model->id(), states_text());
            const auto states = matrix(field(primal.get(), at, "states", k, states_expected.c_str()), at + ".states", states_expected);
            check_shape(states, at + ".states", nx, n, "nx x N", fmt::format("one row per state ({}), one column per node", states_text()));
            p.states = states.transpose();
            const auto controls_expected = fmt::format("an nu x N double matrix, one row per control of {} ({})", m_model->id(), controls_text());
            const auto controls = matrix(field(primal.get(), at, "controls", k, controls_expected.c_str()), at + ".controls", controls_expected);
            check_shape(controls, at + ".controls", nu, n, "nu x N", fmt::format("one row per control ({}), one column per node", controls_text()));
            p.controls = controls.transpose();
            if (dual) {
                const auto d = name("dual");
                if (matvar_t* c = field(dual.get(), d, "dynamics", k, "", false); c != nullptr && numel(c) > 0) {
                    const auto costates = matrix(c, d + ".dynamics", "an nx x N double matrix of the costates");
                    check_shape(costates, d + ".dynamics", nx, n, "nx x N", "one row per state's costate, one column per node");
                    p.costates = costates.transpose();
                }
                if (matvar_t* h = field(dual.get(), d, "Hamiltonian", k, "", false); h != nullptr && numel(h) > 0) {
                    p.hamiltonian = vector(h, d + ".Hamiltonian", "a 1 x N double vector");
                    if (p.hamiltonian->size() != n)
                        fail(d + ".Hamiltonian", fmt::format("{} entries", p.hamiltonian->size()), fmt::format("{}, one per node", n));
                }
            }
            name_columns(p);
            sol.phases.push_back(std::move(p));
        }
    }
};

} // namespace

bool recognises_mat(const std::string& path)
{
    const std::string head = mat_header(path); // NOTE: one read for both signatures
    return is_level5_header(head) || is_v73_header(head);
}

solution read_mat(const std::string& path, const read_limits& limits, const problem_statement& problem)
{
    return mat_file(path, limits, problem).read();
}

} // namespace ocpaudit::detail
