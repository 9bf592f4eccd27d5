#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "plot/error.hpp"
#include "plot/file.hpp"

using namespace quartic::plot;
using namespace plot_test;

TEST_CASE("write_file_atomic writes, replaces, and leaves no temporary", "[file]") {
    ScratchDir dir;
    const std::string path = dir.file("out.bin");
    const std::string bytes("a\0b\nc", 5);
    write_file_atomic(path, bytes);
    CHECK(read_bytes(path) == bytes);
    write_file_atomic(path, "second");
    CHECK(read_bytes(path) == "second");
    int entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path)) {
        ++entries;
        CHECK(e.path().filename() == "out.bin");
    }
    CHECK(entries == 1);
    const auto perms = std::filesystem::status(path).permissions();
    CHECK((perms & std::filesystem::perms::others_read) != std::filesystem::perms::none);
}

TEST_CASE("write_file_atomic reports the path when it cannot write", "[file]") {
    ScratchDir dir;
    const std::string missing = dir.file("no/such/dir/out.png");
    CHECK_THROWS_WITH(write_file_atomic(missing, "x"), Catch::Contains(missing));
}
