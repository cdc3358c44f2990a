// The page's files are found relative to the executable (view_server.h, default_web_root()): a
// copy of playmaker with web/view beside it serves that copy's page, one in bin/ of an install
// serves share/playmaker/web/view, and one with neither falls back to the source tree's. Each
// process is stopped with SIGINT once its match is over, and exits promptly (civetweb's stop
// used to take 2 s).

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>

#include "../ws_test_client.h"
#include "playmaker/source_tree.h"
#include "view_process.h"

namespace playmaker::safety {
namespace {

namespace fs = std::filesystem;

struct Layout {
  fs::path exe;
  fs::path web;  // empty: no page beside it
};

// Copies the build's page (what CMake put beside the build's playmaker) into `to`, its
// index.html marked with `marker`.
void copy_page(const fs::path& to, const std::string& marker) {
  fs::create_directories(to);
  for (const auto& f : fs::directory_iterator(fs::path(PLAYMAKER_BINARY_DIR) / "web" / "view")) {
    fs::copy_file(f.path(), to / f.path().filename(), fs::copy_options::overwrite_existing);
  }
  std::ofstream(to / "index.html", std::ios::app) << "<!-- " << marker << " -->\n";
}

// The page a copy of playmaker at `layout.exe` serves.
std::string served_page(const Layout& layout, const fs::path& dir) {
  fs::create_directories(layout.exe.parent_path());
  fs::copy_file(playmaker_binary(), layout.exe, fs::copy_options::overwrite_existing);
  const fs::path err = dir / (layout.exe.parent_path().filename().string() + "_stderr.txt");
  Process process(
      {layout.exe.string(), "sim", "--view", "0", "--duration", "0.5", "--speed", "max"},
      dir / "stdout.txt", err);
  const std::optional<int> port = wait_for_view_port(err, 20.0);
  EXPECT_TRUE(port.has_value()) << read_text(err);
  if (!port) return {};
  const std::string page = testing_ws::http_body(*port, "/");
  // Once the match is over (the stop handlers are in), SIGINT ends the process promptly.
  EXPECT_TRUE(wait_for_text(err, "until Ctrl-C", 20.0)) << read_text(err);
  const auto stop = std::chrono::steady_clock::now();
  process.signal(SIGINT);
  EXPECT_EQ(process.wait(5.0), std::optional<int>(0));
  EXPECT_LT(std::chrono::steady_clock::now() - stop, std::chrono::milliseconds(1000));
  return page;
}

TEST(ViewWebRoot, ACopiedExecutableServesThePageBesideIt) {
  const fs::path dir =
      fs::temp_directory_path() / ("playmaker_view_web_root_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Layout beside{dir / "beside" / "playmaker", dir / "beside" / "web" / "view"};
  copy_page(beside.web, "the page beside the executable");
  EXPECT_NE(served_page(beside, dir).find("the page beside the executable"), std::string::npos);

  const Layout installed{dir / "installed" / "bin" / "playmaker",
                         dir / "installed" / "share" / "playmaker" / "web" / "view"};
  copy_page(installed.web, "the installed page");
  EXPECT_NE(served_page(installed, dir).find("the installed page"), std::string::npos);

  // Neither: the source tree's page, as it is in the source tree.
  const std::string page = served_page({dir / "alone" / "playmaker", {}}, dir);
  EXPECT_EQ(page, read_text(fs::path(PLAYMAKER_SOURCE_DIR) / "web" / "view" / "index.html"));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace playmaker::safety
