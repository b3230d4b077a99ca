// ocpaudit_fixture_export IN.h5 OUTDIR STEM: the numbers of a version 1 file
// in the other producers' layouts, for the committed fixtures
// (tests/importers/fixtures/make_fixtures.sh): STEM.csv (phases separated by
// a blank line) and, for several phases, STEM_phase_column.csv; the GPOPS-II
// and DIDO layouts as MAT-files version 7.3 written by matio; and STEM.bin,
// the raw float64 numbers make_fixtures.m turns into Octave's -v6 and -v7 files.

#include "mat_files.hpp"

#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

using namespace ocpaudit;

void write_csv(const std::string& path, const solution& sol, const model& m, bool phase_column)
{
    std::ofstream out(path);
    std::vector<std::string> header{"time"};
    if (phase_column) header.emplace_back("phase");
    for (const auto& n : m.state_names()) header.push_back(n);
    for (const auto& n : m.control_names()) header.push_back(n);
    const bool costates = sol.phases[0].costates.has_value();
    const bool hamiltonian = sol.phases[0].hamiltonian.has_value();
    if (costates)
        for (const auto& n : m.state_names()) header.push_back("lambda_" + n);
    if (hamiltonian) header.emplace_back("hamiltonian");
    out << fmt::format("{}\n", fmt::join(header, ","));
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const auto& p = sol.phases[k];
        if (k > 0 && !phase_column) out << '\n';
        for (Eigen::Index i = 0; i < p.nodes(); ++i) {
            // NOTE: fmt's "{}" is the shortest decimal that reads back to the same double.
            std::vector<std::string> row{fmt::format("{}", p.time(i))};
            if (phase_column) row.push_back(std::to_string(k));
            for (Eigen::Index j = 0; j < p.states.cols(); ++j) row.push_back(fmt::format("{}", p.states(i, j)));
            for (Eigen::Index j = 0; j < p.controls.cols(); ++j) row.push_back(fmt::format("{}", p.controls(i, j)));
            if (costates)
                for (Eigen::Index j = 0; j < p.costates->cols(); ++j) row.push_back(fmt::format("{}", (*p.costates)(i, j)));
            if (hamiltonian) row.push_back(fmt::format("{}", (*p.hamiltonian)(i)));
            out << fmt::format("{}\n", fmt::join(row, ","));
        }
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

/// A phase's mesh in GPOPS-II's terms; empty where the phase declares no LGR mesh.
struct gpops_mesh {
    std::vector<double> colpoints;
    std::vector<double> fraction;
};

gpops_mesh gpops_mesh_of(const phase& p)
{
    gpops_mesh out;
    if (!p.mesh) return out;
    if (p.mesh->points != mesh_points::lgr) {
        std::cerr << "ocpaudit_fixture_export: a declared mesh that is not LGR has no GPOPS-II form; left out\n";
        return out;
    }
    const auto n = p.nodes();
    const double span = p.time(n - 1) - p.time(0);
    for (std::size_t j = 0; j < p.mesh->intervals(); ++j) {
        const auto [first, last] = p.mesh->interval(j, n);
        out.colpoints.push_back(static_cast<double>(last - first));
        // NOTE: GPOPS-II's fraction is the number its user set (0.1 for 10 equal
        // intervals); the times give it to rounding, so it is rounded to 12 digits.
        out.fraction.push_back(std::round((p.time(last) - p.time(first)) / span * 1e12) / 1e12);
    }
    return out;
}

void write_raw(const std::string& path, const solution& sol, const std::vector<gpops_mesh>& meshes)
{
    std::ofstream out(path, std::ios::binary);
    const auto put_int = [&](std::int32_t v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); };
    const auto put = [&](const Eigen::MatrixXd& m) {
        out.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(m.size() * sizeof(double)));
    };
    put_int(static_cast<std::int32_t>(sol.phases.size()));
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const auto& p = sol.phases[k];
        const auto& mesh = meshes[k];
        put_int(static_cast<std::int32_t>(p.nodes()));
        put_int(static_cast<std::int32_t>(p.states.cols()));
        put_int(static_cast<std::int32_t>(p.controls.cols()));
        put_int(p.costates ? 1 : 0);
        put_int(p.hamiltonian ? 1 : 0);
        put_int(static_cast<std::int32_t>(mesh.colpoints.size()));
        put(p.time);
        put(p.states);
        put(p.controls);
        if (p.costates) put(*p.costates);
        if (p.hamiltonian) put(*p.hamiltonian);
        for (const auto* v : {&mesh.colpoints, &mesh.fraction})
            out.write(reinterpret_cast<const char*>(v->data()), static_cast<std::streamsize>(v->size() * sizeof(double)));
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::cerr << "usage: ocpaudit_fixture_export IN.h5 OUTDIR STEM\n";
        return 2;
    }
    try {
        const solution sol = read_solution(argv[1]);
        const auto m = make_model(sol.model, sol.parameters);
        const std::string base = std::string(argv[2]) + "/" + argv[3];
        write_csv(base + ".csv", sol, *m, false);
        if (sol.phases.size() > 1) write_csv(base + "_phase_column.csv", sol, *m, true);
        std::vector<gpops_mesh> meshes;
        test::gpops_options options;
        for (const auto& p : sol.phases) {
            meshes.push_back(gpops_mesh_of(p));
            options.colpoints.push_back(meshes.back().colpoints);
            options.fraction.push_back(meshes.back().fraction);
        }
        const auto with_mesh = std::count_if(meshes.begin(), meshes.end(), [](const auto& m) { return !m.colpoints.empty(); });
        if (with_mesh == 0) options = {};
        else if (with_mesh != static_cast<std::ptrdiff_t>(meshes.size()))
            throw std::runtime_error("an LGR mesh on some phases only: GPOPS-II's setup.mesh has one on every phase");
        const auto output = test::gpops_output(sol, options);
        test::write_mat(base + "_gpops_v73.mat", MAT_FT_MAT73, {output.get()});
        const auto primal = test::dido_primal(sol);
        const auto dual = test::dido_dual(sol);
        test::write_mat(base + "_dido_v73.mat", MAT_FT_MAT73, {primal.get(), dual.get()});
        write_raw(base + ".bin", sol, meshes);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "ocpaudit_fixture_export: " << e.what() << '\n';
        return 2;
    }
}
