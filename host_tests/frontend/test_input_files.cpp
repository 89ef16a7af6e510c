// What every reader accepts as an input file (issue 12): regular files
// only, refused at once otherwise (a FIFO must not block), and a size cap
// per format, tested on sparse files (no disk, no reading).
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "mpso_host/octomap.hpp"
#include "mpso_host/scenario.hpp"
#include "support/temp_dir.hpp"
#include "support/refusals.hpp"

namespace fs = std::filesystem;

namespace {

using mpso_test::mentions;

using mpso_test::TempDir;

std::string sparse(const TempDir& d, const std::string& name, unsigned long long bytes) {
  const std::string p = d.file(name);
  { std::ofstream(p.c_str()); }
  fs::resize_file(p, bytes);
  return p;
}

constexpr unsigned long long kMiB = 1ULL << 20U;

}  // namespace

TEST_CASE("input files: kinds and caps by name") {
  using mpso_host::InputKind;
  CHECK(mpso_host::input_kind("a/b.3dmap") == InputKind::kMovingAiMap);
  CHECK(mpso_host::input_kind("A1.3dmap.3dscen") == InputKind::kMovingAiScen);
  CHECK(mpso_host::input_kind("x.bt") == InputKind::kOctomapBinary);
  CHECK(mpso_host::input_kind("x.ot") == InputKind::kOctomapFull);
  CHECK(mpso_host::input_kind("m.plan") == InputKind::kOther);
  CHECK(mpso_host::max_input_bytes(InputKind::kScenarioJson) == 2048 * kMiB);
  CHECK(mpso_host::max_input_bytes(InputKind::kMovingAiMap) == 1536 * kMiB);
  CHECK(mpso_host::max_input_bytes(InputKind::kMovingAiScen) == 64 * kMiB);
  CHECK(mpso_host::max_input_bytes(InputKind::kOctomapBinary) == 256 * kMiB);
  CHECK(mpso_host::max_input_bytes(InputKind::kOctomapFull) == 1024 * kMiB);
  CHECK(mpso_host::max_input_bytes(InputKind::kOther) == 16 * kMiB);
}

TEST_CASE("input files: a directory, a FIFO and a device are refused at once") {
  TempDir d("mpso-input");
  mpso_host::Scenario s;
  std::string text;
  CHECK(mentions(mpso_host::load_scenario_json(d.path.string(), s), "is a directory, not a regular file"));
  CHECK(mentions(mpso_host::read_text_file(d.path.string(), text), "is a directory"));
  // A FIFO with no writer: open() without O_NONBLOCK would wait forever.
  const std::string fifo = d.file("in.json");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(mentions(mpso_host::load_scenario_json(fifo, s), "is a FIFO, not a regular file"));
  CHECK(mentions(mpso_host::load_scenario_file(fifo, s), "is a FIFO"));
  const std::string fifo_map = d.file("in.3dmap");
  REQUIRE(mkfifo(fifo_map.c_str(), 0600) == 0);
  CHECK(mentions(mpso_host::load_movingai_map(fifo_map, s), "is a FIFO"));
  // /dev/zero never ends: it must not be read at all, under any format's name.
  CHECK(mentions(mpso_host::load_scenario_json("/dev/zero", s), "/dev/zero is a character device"));
  CHECK(mentions(mpso_host::read_text_file("/dev/zero", text), "is a character device"));
  for (const char* name : {"zero.json", "zero.3dmap", "zero.bt", "zero.ot", "zero.plan"}) {
    const std::string link = d.file(name);
    fs::create_symlink("/dev/zero", link);
    CHECK(mentions(mpso_host::load_scenario_file(link, s), "is a character device"));
  }
  const std::string map = d.file("tiny.3dmap");
  { std::ofstream(map.c_str()) << "voxel 4 4 4\n1 1 1\n"; }
  CHECK(mentions(mpso_host::load_movingai(map, "/dev/zero", 0, s, nullptr), "/dev/zero is a character device"));
  CHECK(mentions(mpso_host::load_octomap(d.file("zero.bt"), {}, s), "is a character device"));
  CHECK(mentions(mpso_host::load_scenario_json(d.file("missing.json"), s), "cannot open"));
}

TEST_CASE("input files: each format's cap, with its own message") {
  TempDir d("mpso-input");
  mpso_host::Scenario s;
  s.name = "untouched";
  CHECK(mentions(mpso_host::load_scenario_json(sparse(d, "big.json", 2048 * kMiB + 1), s),
                 "big.json: scenario JSON larger than 2048 MiB; refused"));
  CHECK(mentions(mpso_host::load_scenario_file(d.file("big.json"), s), "scenario JSON larger than 2048 MiB"));
  // At the cap it is read (and these zero bytes are not JSON); streaming, so nothing is held.
  CHECK(mentions(mpso_host::load_scenario_json(sparse(d, "at-cap.json", 2048 * kMiB), s), "malformed JSON"));
  CHECK(mentions(mpso_host::load_movingai_map(sparse(d, "big.3dmap", 1536 * kMiB + 1), s),
                 "Moving AI map larger than 1536 MiB"));
  const std::string map = d.file("tiny.3dmap");
  { std::ofstream(map.c_str()) << "voxel 4 4 4\n1 1 1\n"; }
  CHECK(mentions(mpso_host::load_movingai(map, sparse(d, "tiny.3dmap.3dscen", 64 * kMiB + 1), 0, s, nullptr),
                 "Moving AI scenario file larger than 64 MiB"));
  CHECK(mentions(mpso_host::load_octomap(sparse(d, "big.bt", 256 * kMiB + 1), {}, s), "OctoMap file larger than 256 MiB"));
  CHECK(mentions(mpso_host::load_octomap(sparse(d, "big.ot", 1024 * kMiB + 1), {}, s), "OctoMap file larger than 1024 MiB"));
  std::string text = "untouched";
  CHECK(mentions(mpso_host::read_text_file(sparse(d, "big.plan", 16 * kMiB + 1), text), "input file larger than 16 MiB"));
  CHECK(text == "untouched");
  CHECK(s.name == "untouched");
  REQUIRE(mpso_host::read_text_file(sparse(d, "at-cap.plan", 16 * kMiB), text) == "");
  CHECK(text.size() == 16 * kMiB);
}

TEST_CASE("input files: read_text_file returns every byte") {
  TempDir d("mpso-input");
  const std::string p = d.file("bytes.bin");
  std::string bytes;
  for (int i = 0; i < 100000; ++i) bytes += static_cast<char>(i * 7 % 256);
  { std::ofstream(p.c_str(), std::ios::binary) << bytes; }
  std::string got;
  REQUIRE(mpso_host::read_text_file(p, got) == "");
  CHECK(got == bytes);
  const std::string empty = d.file("empty.txt");
  { std::ofstream(empty.c_str()); }
  got = "x";
  REQUIRE(mpso_host::read_text_file(empty, got) == "");
  CHECK(got.empty());
}
