// OctoMap in and out (mpso_host/octomap.hpp), on octrees built here in code:
// occupied, free and unknown voxels, pruned leaves, .bt and .ot, a box in
// metres, start/goal in metres, and every kind of broken file (one line of
// error, nothing from OctoMap on std::cerr).
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <octomap/OcTree.h>

#include "mpso/mpso.hpp"
#include "mpso_host/octomap.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/worldgen.hpp"
#include "support/grid_compare.hpp"
#include "support/refusals.hpp"

namespace {

constexpr int kOrigin = 32768;  // the key of the voxel [0, res) on an axis

octomap::OcTreeKey key(int x, int y, int z) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(x + kOrigin), static_cast<octomap::key_type>(y + kOrigin),
                            static_cast<octomap::key_type>(z + kOrigin));
}

// Voxels (0..3, 0..2, 0..1) known at 0.5 m: free, but (1, 1, 0) occupied and
// (3, 2, 1) unknown.
void small_world(octomap::OcTree& t) {
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) {
        if (x == 3 && y == 2 && z == 1) continue;
        t.updateNode(key(x, y, z), x == 1 && y == 1 && z == 0);
      }
}

std::string bt_of(octomap::OcTree& t) {
  std::ostringstream o;
  REQUIRE(t.writeBinary(o));
  return o.str();
}

std::string ot_of(const octomap::OcTree& t) {
  std::ostringstream o;
  REQUIRE(t.write(o));
  return o.str();
}

using Grid = mpso::OccupancyGrid<64, 64, 64>;

using mpso_test::mentions;

// Parses and checks that the error, if any, is one line and OctoMap said nothing.
std::string parse(const std::string& bytes, const mpso_host::OctomapOptions& opt, mpso_host::Scenario& out) {
  std::ostringstream seen;
  std::streambuf* old = std::cerr.rdbuf(seen.rdbuf());
  const std::string e = mpso_host::parse_octomap(bytes, "map.bt", opt, out);
  std::cerr.rdbuf(old);
  CHECK(seen.str() == "");
  CHECK(e.find('\n') == std::string::npos);
  return e;
}

std::string error_of(const std::string& bytes, const mpso_host::OctomapOptions& opt = {}) {
  mpso_host::Scenario s;
  return parse(bytes, opt, s);
}

}  // namespace

TEST_CASE("octomap: occupied, free and unknown voxels, .bt and .ot alike") {
  octomap::OcTree tree(0.5);
  small_world(tree);
  const std::string ot = ot_of(tree);  // before writeBinary() turns the tree into its maximum likelihood
  const std::string bt = bt_of(tree);
  for (const std::string* bytes : {&bt, &ot}) {
    CAPTURE(bytes == &bt ? "bt" : "ot");
    mpso_host::Scenario s;
    REQUIRE(parse(*bytes, {}, s) == "");
    CHECK(s.name == "map.bt");
    CHECK(s.extent[0] == 4);
    CHECK(s.extent[1] == 3);
    CHECK(s.extent[2] == 2);
    CHECK(s.start == mpso_host::kNoCell);
    CHECK(s.frame.cell_size == 0.5);
    CHECK_FALSE(s.frame.has_geodetic);
    for (const double o : s.frame.map_offset_m) CHECK(o == 0.25);  // the centre of voxel key 32768
    static Grid g;
    REQUIRE(mpso_host::fill_grid(s, g) == mpso::Status::kOk);
    CHECK(g.blocked(1, 1, 0));  // occupied
    CHECK(g.blocked(3, 2, 1));  // unknown: occupied by default
    CHECK(g.occupied_count() == 2U);

    mpso_host::OctomapOptions free_unknown;
    free_unknown.unknown_free = true;
    REQUIRE(parse(*bytes, free_unknown, s) == "");
    REQUIRE(mpso_host::fill_grid(s, g) == mpso::Status::kOk);
    CHECK(g.blocked(1, 1, 0));
    CHECK_FALSE(g.blocked(3, 2, 1));
    CHECK(g.occupied_count() == 1U);
  }
}

TEST_CASE("octomap: pruned leaves cover every voxel of their cube") {
  octomap::OcTree tree(0.25);
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) tree.updateNode(key(x, y, z), true);
  tree.updateNode(key(8, 0, 0), false);
  tree.prune();
  bool coarse = false;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) coarse = coarse || it.getDepth() < 16U;
  REQUIRE(coarse);  // the 8^3 block is one leaf of depth 13
  mpso_host::Scenario s;
  REQUIRE(parse(bt_of(tree), {}, s) == "");
  CHECK(s.extent[0] == 9);
  CHECK(s.extent[1] == 8);
  CHECK(s.extent[2] == 8);
  static Grid g;
  REQUIRE(mpso_host::fill_grid(s, g) == mpso::Status::kOk);
  CHECK(g.blocked(0, 0, 0));
  CHECK(g.blocked(7, 7, 7));
  CHECK_FALSE(g.blocked(8, 0, 0));
  CHECK(g.blocked(8, 1, 0));  // unknown
  CHECK(g.occupied_count() == 9U * 8U * 8U - 1U);
  CHECK(s.boxes.size() + s.cells.size() <= 4U);  // merged into boxes, not 575 cells
}

TEST_CASE("octomap: a box in metres selects the voxels whose centres it holds") {
  octomap::OcTree tree(0.5);
  small_world(tree);
  const std::string bt = bt_of(tree);
  mpso_host::OctomapOptions opt;
  opt.has_bbox = true;
  // Centres are 0.25, 0.75, ...: x 0.3..1.3 holds 0.75 and 1.25 (voxels 1, 2).
  const double lo[3] = {0.3, -1.0, 0.0}, hi[3] = {1.3, 0.5, 0.25};
  for (int a = 0; a < 3; ++a) {
    opt.bbox_min_m[a] = lo[a];
    opt.bbox_max_m[a] = hi[a];
  }
  mpso_host::Scenario s;
  REQUIRE(parse(bt, opt, s) == "");
  CHECK(s.extent[0] == 2);  // voxels 1, 2
  CHECK(s.extent[1] == 3);  // voxels -2, -1 (unknown), 0
  CHECK(s.extent[2] == 1);  // voxel 0
  CHECK(s.frame.map_offset_m[0] == 0.75);
  CHECK(s.frame.map_offset_m[1] == -0.75);
  CHECK(s.frame.map_offset_m[2] == 0.25);
  static Grid g;
  REQUIRE(mpso_host::fill_grid(s, g) == mpso::Status::kOk);
  CHECK(g.blocked(0, 0, 0));  // unknown row y = -2
  CHECK(g.blocked(1, 1, 0));  // unknown row y = -1
  CHECK_FALSE(g.blocked(0, 2, 0));  // voxel (1, 0, 0): free
  CHECK_FALSE(g.blocked(1, 2, 0));

  // A box over unknown space only, or narrower than a voxel, or beyond the octree.
  const struct {
    double x_min, x_max;
    const char* error;
  } refused[] = {{10.0, 12.0, "no known voxel inside the box"},
                 {0.3, 0.7, "no voxel centre on the x axis"},
                 {0.3, 1e9, "beyond the octree's range"}};
  for (const auto& box : refused) {
    opt.bbox_min_m[0] = box.x_min;
    opt.bbox_max_m[0] = box.x_max;
    CAPTURE(box.error);
    CHECK(mentions(error_of(bt, opt), box.error));
  }
}

TEST_CASE("octomap: start and goal in metres are the cells of the voxels holding them") {
  octomap::OcTree tree(0.5);
  small_world(tree);
  const std::string bt = bt_of(tree);
  mpso_host::OctomapOptions opt;
  opt.has_start = opt.has_goal = true;
  const double start[3] = {0.0, 0.0, 0.0}, goal[3] = {1.99, 1.49, 0.51};
  for (int a = 0; a < 3; ++a) {
    opt.start_m[a] = start[a];
    opt.goal_m[a] = goal[a];
  }
  mpso_host::Scenario s;
  REQUIRE(parse(bt, opt, s) == "");
  CHECK(s.start == mpso::Cell{0, 0, 0});
  CHECK(s.goal == mpso::Cell{3, 2, 1});
  opt.goal_m[0] = 2.0;  // the next voxel, outside the box
  CHECK(mentions(error_of(bt, opt), "goal (2, 1.49, 0.51) m is outside the map's box: x [0, 2], y [0, 1.5], z [0, 1] m"));
  opt.goal_m[0] = 1.0;
  opt.start_m[2] = -0.01;
  CHECK(mentions(error_of(bt, opt), "start (0, 0, -0.01) m is outside"));
  opt.start_m[2] = 1e300;
  CHECK(mentions(error_of(bt, opt), "start (0, 0, 1e+300) m is outside"));
}

TEST_CASE("octomap: broken and foreign files are one line of error") {
  octomap::OcTree tree(0.5);
  small_world(tree);
  const std::string bt = bt_of(tree);
  const std::string ot = ot_of(tree);
  REQUIRE(error_of(bt) == "");
  CHECK(mentions(error_of(""), "map.bt: empty file, not an OctoMap octree"));
  CHECK(mentions(error_of("hello world\n"), "not an OctoMap octree"));
  CHECK(mentions(error_of("{\"name\": \"a json scenario\"}"), "not an OctoMap octree"));
  // Truncated anywhere: in the header, right after it, inside the data.
  const std::size_t data = bt.find("data\n") + 5;
  CHECK(mentions(error_of(bt.substr(0, 40)), "no \"data\" line"));
  CHECK(mentions(error_of(bt.substr(0, data)), "truncated"));
  for (std::size_t cut = data + 1; cut < bt.size(); ++cut) CHECK(mentions(error_of(bt.substr(0, cut)), "truncated"));
  const std::size_t ot_data = ot.find("data\n") + 5;
  for (std::size_t cut = ot_data; cut < ot.size(); cut += 3) CHECK(mentions(error_of(ot.substr(0, cut)), "truncated"));
  // Bytes after the tree, a wrong node count, a bad resolution, an empty tree.
  CHECK(mentions(error_of(bt + "x"), "1 bytes follow the tree data"));
  std::string wrong = bt;
  wrong.replace(wrong.find("size "), 5, "size 1");  // "size 1N..." announces other nodes
  CHECK(mentions(error_of(wrong), "announces"));
  std::string res = bt;
  res.replace(res.find("res 0.5"), 7, "res 0.0");
  CHECK(mentions(error_of(res), "resolution \"0.0\" is not a positive number"));
  res.replace(res.find("res 0.0"), 7, "res nan");
  CHECK(mentions(error_of(res), "resolution \"nan\""));
  CHECK(mentions(error_of("# Octomap OcTree binary file\nid OcTree\nsize 0\nres 0.1\ndata\n"), "no known voxels"));
  CHECK(mentions(error_of("# Octomap OcTree binary file\nsize 3\nres 0.1\ndata\n"), "no \"id\""));
  std::string colour = ot;
  colour.replace(colour.find("id OcTree"), 9, "id ColorOcTree");
  CHECK(mentions(error_of(colour), "ColorOcTree"));
  // A forged tree that nests deeper than 16 levels: every node says "11" for child 0.
  std::string deep = "# Octomap OcTree binary file\nid OcTree\nsize 18\nres 0.1\ndata\n";
  for (int i = 0; i < 17; ++i) deep += std::string("\x03\x00", 2);
  CHECK(mentions(error_of(deep), "below the deepest level"));
  // A .ot node whose log-odds is NaN.
  std::string nan_ot = ot;
  for (std::size_t i = 0; i < 4; ++i) nan_ot[ot_data + i] = "\x00\x00\xc0\x7f"[i];
  CHECK(mentions(error_of(nan_ot), "not a finite number"));
}

TEST_CASE("octomap: a map larger than the reader's box is refused before it is allocated") {
  octomap::OcTree tree(1.0);
  tree.updateNode(key(-30000, 0, 0), true);
  tree.updateNode(key(30000, 0, 0), true);
  const std::string e = error_of(bt_of(tree));
  CHECK(mentions(e, "60001 x 1 x 1 voxels"));
  CHECK(mentions(e, "--bbox"));
}

TEST_CASE("octomap: a scenario written as .bt reads back to the same cells, keys = cell + 32768") {
  const mpso_host::Scenario world = mpso_host::generate_urban(25, 7U);
  for (const double res : {0.5, 0.1234567891}) {
    std::string bt;
    REQUIRE(mpso_host::scenario_to_octomap(world, res, bt) == "");
    mpso_host::Scenario back;
    REQUIRE(parse(bt, {}, back) == "");
    CHECK(back.frame.cell_size == res);
    CHECK(back.frame.map_offset_m[0] == 0.5 * res);
    static Grid a, b;
    REQUIRE(mpso_host::fill_grid(world, a) == mpso::Status::kOk);
    REQUIRE(mpso_host::fill_grid(back, b) == mpso::Status::kOk);
    CHECK(mpso_test::differing_cells(a, b) == 0);
    // OctoMap itself sees every cell known, at the key the convention says.
    octomap::OcTree t(res);
    std::istringstream in(bt);
    REQUIRE(t.readBinary(in));
    for (const mpso::Cell c : {mpso::Cell{0, 0, 0}, mpso::Cell{24, 24, 24}, world.start, world.goal, world.boxes[0].min}) {
      const octomap::OcTreeNode* n = t.search(key(c.x, c.y, c.z));
      REQUIRE(n != nullptr);
      CHECK(t.isNodeOccupied(n) == a.blocked(c));
      const octomap::OcTreeKey k = t.coordToKey((c.x + 0.5) * res, (c.y + 0.5) * res, (c.z + 0.5) * res);
      CHECK(k == key(c.x, c.y, c.z));
    }
  }
  std::string bt;
  CHECK(mentions(mpso_host::scenario_to_octomap(world, 0.0, bt), "not a positive number"));
  CHECK(mentions(mpso_host::scenario_to_octomap(world, -1.0, bt), "not a positive number"));
}

TEST_CASE("octomap: files on disk, by load_octomap and load_scenario_file") {
  octomap::OcTree tree(0.5);
  small_world(tree);
  const std::string path = "test_octomap_small.bt";
  {
    std::ofstream f(path, std::ios::binary);
    f << bt_of(tree);
  }
  mpso_host::Scenario s;
  REQUIRE(mpso_host::load_scenario_file(path, s) == "");
  CHECK(s.extent[0] == 4);
  CHECK(s.name == path);
  CHECK(mentions(mpso_host::load_octomap("/nonexistent/x.bt", {}, s), "cannot open /nonexistent/x.bt"));
  {
    std::ofstream f(path, std::ios::binary);
    f << "not an octree";
  }
  CHECK(mentions(mpso_host::load_octomap(path, {}, s), path + ": not an OctoMap octree"));
  (void)std::remove(path.c_str());
}
