// `gouge plot ...`: the gouge Python package's plot command (python/gouge/
// plot.py), run by Debian's /usr/bin/python3 (GOUGE_PYTHON overrides) with
// the package on PYTHONPATH: installed, share/gouge/python beside the
// binary's prefix; in a build tree, the source's python/.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.hpp"
#include "gouge/error.hpp"

namespace gouge::cli {

int cmd_plot(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "gouge" / "python");
  candidates.emplace_back(GOUGE_SOURCE_PYTHON_DIR);
  std::string dir;
  for (const auto& c : candidates)
    if (fs::exists(c / "gouge" / "plot.py")) {
      dir = c.string();
      break;
    }
  if (dir.empty()) throw Error("the gouge Python package is not installed (looked in share/gouge/python and " +
                               std::string(GOUGE_SOURCE_PYTHON_DIR) + ")");
  const char* old = std::getenv("PYTHONPATH");
  const std::string path = dir + (old && *old ? ":" + std::string(old) : "");
  ::setenv("PYTHONPATH", path.c_str(), 1);
  const char* py = std::getenv("GOUGE_PYTHON");
  const std::string python = py && *py ? py : "/usr/bin/python3";
  std::vector<std::string> args = {python, "-m", "gouge.plot"};
  for (int i = 0; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  ::execv(python.c_str(), cargs.data());
  throw Error("cannot run " + python + ": " + std::strerror(errno));
}

}  // namespace gouge::cli
