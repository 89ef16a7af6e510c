// A fresh directory per test case (under the system's temporary directory),
// removed at the end, even where a test took its write permission away.
#pragma once

#include <doctest/doctest.h>

#include <stdlib.h>  // mkdtemp

#include <cstddef>
#include <filesystem>
#include <string>
#include <system_error>

namespace mpso_test {

class TempDir {
 public:
  // `prefix` names the directory (prefix-XXXXXX), so that a leftover says whose it is.
  explicit TempDir(const std::string& prefix) {
    std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path / name).string(); }

  // Entries directly inside, to check that nothing (no temporary) was left.
  std::size_t entries() const {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(path)) {
      (void)e;
      ++n;
    }
    return n;
  }

  std::filesystem::path path;
};

}  // namespace mpso_test
