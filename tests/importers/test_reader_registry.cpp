// The reader table (importers/src/reader_registry.cpp): a file is read by the
// reader whose signature check recognises it, the default (HDF5) otherwise, so
// a new format is one reader file and one registration line. Oracle: the HDF5
// specification's signature (8 bytes at 0, or after a user block at 512, 1024,
// 2048, ...).

#include "raw_readers.hpp"
#include "test_files.hpp"

#include "ocpaudit/importers/solution_writer.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ocpaudit::test {
namespace {

std::vector<char> bytes_of(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<char>& bytes)
{
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(reader_registry, hdf5_is_registered_first_as_the_default)
{
    const auto& readers = detail::registered_readers();
    ASSERT_FALSE(readers.empty());
    EXPECT_EQ(readers.front().format, "hdf5");
    for (const auto& r : readers) {
        EXPECT_NE(r.recognises, nullptr) << r.format;
        EXPECT_NE(r.read, nullptr) << r.format;
        EXPECT_FALSE(r.description.empty()) << r.format;
    }
}

bool recognised_as_hdf5(const std::string& path) { return detail::registered_readers().front().recognises(path); }

TEST(reader_registry, the_hdf5_signature_is_recognised_at_0_and_after_a_user_block)
{
    temp_dir dir;
    const std::string written = dir.file("written.h5");
    write_solution(written, one_phase_solution());
    EXPECT_TRUE(recognised_as_hdf5(written));
    EXPECT_EQ(detail::reader_for(written).format, "hdf5");

    // The same bytes behind a 512-byte user block: still HDF5 by the specification.
    std::vector<char> shifted(512, '\0');
    const auto original = bytes_of(written);
    shifted.insert(shifted.end(), original.begin(), original.end());
    const std::string blocked = dir.file("user_block.h5");
    write_bytes(blocked, shifted);
    EXPECT_TRUE(recognised_as_hdf5(blocked));

    // Text, an empty file, a signature one byte off, a missing file: not HDF5.
    const std::string text = dir.file("text.csv");
    write_bytes(text, {'t', ',', 'r', '\n', '0', ',', '1', '\n'});
    EXPECT_FALSE(recognised_as_hdf5(text));
    const std::string empty = dir.file("empty.h5");
    write_bytes(empty, {});
    EXPECT_FALSE(recognised_as_hdf5(empty));
    std::vector<char> off(original);
    off.insert(off.begin(), '\0');
    const std::string misplaced = dir.file("misplaced.h5");
    write_bytes(misplaced, off);
    EXPECT_FALSE(recognised_as_hdf5(misplaced));
    EXPECT_FALSE(recognised_as_hdf5(dir.file("absent.h5")));
    // Unrecognised files go to the default reader, whose own message names the defect.
    EXPECT_EQ(detail::reader_for(text).format, "hdf5");
}

} // namespace
} // namespace ocpaudit::test
